// Vertical levels that are not a regular lattice (WRF eta levels, stretched PALM grids, ENVI-met's
// telescoping layers): the height of each layer's centre in metres above the grid's bottom face.
// The faces between the layers follow from the centres: the bottom face is at 0 and each centre
// lies halfway between its two faces, as it does in these models (f[k+1] = 2 c[k] - f[k]); for
// centres no such faces fit (each centre must lie between its faces), the faces are the midpoints
// between centres and the top layer is as thick above its centre as below. Shared by the
// converter, the nodes, the renderer and the pages, so a layer is at the same height everywhere.

/** The faces of the layers (one more than the centres), bottom (0) to top, in metres. */
export function levelFaces(centres) {
  const n = centres.length;
  const faces = new Float64Array(n + 1);
  let fits = true;
  for (let k = 0; k < n && fits; k++) {
    faces[k + 1] = 2 * centres[k] - faces[k];
    fits = faces[k + 1] > centres[k] && (k + 1 === n || faces[k + 1] < centres[k + 1]);
  }
  if (fits) return faces;
  for (let k = 1; k < n; k++) faces[k] = (centres[k - 1] + centres[k]) / 2;
  faces[n] = n === 1 ? 2 * centres[0] : 2 * centres[n - 1] - faces[n - 1];
  return faces;
}

/** The height of layer k's centre above a grid's bottom face, in metres, even or not. */
export function layerCentre(grid, k) {
  return Array.isArray(grid.levels) ? grid.levels[k] : (k + 0.5) * grid.spacing[2];
}

/** The height of a grid's box in metres: its top face. */
export function gridHeight(grid) {
  if (Array.isArray(grid.levels)) return levelFaces(grid.levels).at(-1);
  return grid.dimensions[2] * grid.spacing[2];
}

/**
 * A height (metres above the bottom face) as a continuous layer coordinate: k + 0.5 at layer k's
 * centre, 0 at the bottom face and n at the top, linear in between, as the ray caster samples.
 */
export function heightToLayer(centres, height) {
  const n = centres.length;
  const faces = levelFaces(centres);
  if (height <= centres[0]) return (0.5 * Math.max(0, height)) / centres[0];
  if (height >= centres[n - 1]) {
    const top = faces[n];
    return n - 0.5 + (0.5 * (Math.min(height, top) - centres[n - 1])) / (top - centres[n - 1]);
  }
  let k = 0;
  while (centres[k + 1] < height) k++;
  return k + 0.5 + (height - centres[k]) / (centres[k + 1] - centres[k]);
}

/** A layer coordinate (as heightToLayer gives) back to metres above the bottom face. */
export function layerToHeight(centres, layer) {
  const n = centres.length;
  const faces = levelFaces(centres);
  if (layer <= 0.5) return 2 * Math.max(0, layer) * centres[0];
  if (layer >= n - 0.5)
    return centres[n - 1] + 2 * (Math.min(layer, n) - (n - 0.5)) * (faces[n] - centres[n - 1]);
  const k = Math.floor(layer - 0.5);
  return centres[k] + (layer - 0.5 - k) * (centres[k + 1] - centres[k]);
}

/**
 * The table the ray caster reads to turn a position in the box (0 at the bottom, 1 at the top)
 * into a texture coordinate of the layers (0..1): `size` entries at heights i / (size - 1),
 * read with linear interpolation between neighbours.
 */
export function levelMap(centres, size = 1024) {
  const n = centres.length;
  const top = levelFaces(centres)[n];
  const map = new Float32Array(size);
  for (let i = 0; i < size; i++) map[i] = heightToLayer(centres, (i / (size - 1)) * top) / n;
  return map;
}

/** Metres per unit of layer coordinate at a layer coordinate: the slope of layerToHeight there. */
export function metresPerLayer(centres, layer) {
  const n = centres.length;
  if (layer <= 0.5) return 2 * centres[0];
  if (layer >= n - 0.5) return 2 * (levelFaces(centres)[n] - centres[n - 1]);
  const k = Math.floor(layer - 0.5);
  return centres[k + 1] - centres[k];
}
