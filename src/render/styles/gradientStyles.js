// What the styles that read the codes' gradient share: the problems they say (Canyon computes the
// gradient from the codes; a given surfaceNormals texture is not read).

/** The problems of a gradient style's description, named after its node. */
export function gradientProblems(node, style) {
  return style.surfaceNormals
    ? [
        `${node} surfaceNormals are not read by Canyon; its normals come from the codes' gradient (central differences)`,
      ]
    : [];
}
