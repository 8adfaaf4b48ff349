// STL files for tests: boxes as triangles, written as ASCII or binary STL.

/** The 12 triangles of an axis-aligned box [x0, y0, z0, x1, y1, z1], wound outward. */
export function boxTriangles([x0, y0, z0, x1, y1, z1]) {
  const p = (i) => [i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? z1 : z0];
  const quads = [
    [0, 2, 3, 1], // bottom
    [4, 5, 7, 6], // top
    [0, 1, 5, 4], // south
    [2, 6, 7, 3], // north
    [0, 4, 6, 2], // west
    [1, 3, 7, 5], // east
  ];
  return quads.flatMap(([a, b, c, d]) => [
    [p(a), p(b), p(c)],
    [p(a), p(c), p(d)],
  ]);
}

/** ASCII STL text of triangles [[x, y, z] × 3]. */
export function asciiStl(triangles) {
  const facets = triangles.map(
    (t) =>
      `facet normal 0 0 0\n outer loop\n${t.map((v) => `  vertex ${v.join(' ')}`).join('\n')}\n endloop\nendfacet`,
  );
  return `solid district\n${facets.join('\n')}\nendsolid district\n`;
}

/** Binary STL bytes of triangles [[x, y, z] × 3]. */
export function binaryStl(triangles) {
  const bytes = Buffer.alloc(84 + 50 * triangles.length);
  bytes.write('binary STL written by a Canyon test', 0, 'latin1');
  bytes.writeUInt32LE(triangles.length, 80);
  triangles.forEach((t, n) =>
    t.flat().forEach((value, v) => bytes.writeFloatLE(value, 84 + 50 * n + 12 + 4 * v)),
  );
  return bytes;
}
