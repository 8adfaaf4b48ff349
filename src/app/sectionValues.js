// The values of the sections the viewer draws, from a frame's voxel values (decoded from its
// codes: interpolating codes would be the same only while the range is linear, and a missing
// code 0 would be taken for a low value): the horizontal section at a height interpolated between
// the two layers around it, the vertical one at a distance interpolated between the two columns
// (or rows) of cells around it (src/shared/sectionSample.js says how, buildings included).
import { axisSample, gridAxis, sampleValue } from '../shared/sectionSample.js';
import { gridHeight, heightToLayer } from '../shared/levels.js';

/**
 * The horizontal section at `metres` above the grid's bottom: values i + nx j (j = 0 the southern
 * row, NaN missing) from `value(i, j, k)`, the extent it spans (metres), its sample (the two
 * layers and the rule) and `layer`, the layer whose span holds the height (what the probe reads).
 */
export function horizontalValues(value, grid, metres) {
  const [nx, ny, nz] = grid.dimensions;
  const sample = axisSample(gridAxis(grid, 2), metres);
  const values = new Float32Array(nx * ny);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++)
      values[i + nx * j] = sampleValue(
        value(i, j, sample.lower),
        value(i, j, sample.upper),
        sample,
      );
  const layer = Array.isArray(grid.levels)
    ? heightToLayer(grid.levels, metres)
    : metres / grid.spacing[2];
  return {
    kind: 'horizontal',
    metres,
    values,
    width: nx,
    height: ny,
    extent: [
      [0, nx * grid.spacing[0]],
      [0, ny * grid.spacing[1]],
    ],
    sample,
    layer: Math.min(nz - 1, Math.max(0, Math.floor(layer))),
  };
}

/**
 * The vertical section at `metres` along `axis` (0 x, 1 y): values c + across r along the other
 * horizontal axis, rows from the bottom of the grid up (even layers one row each; uneven ones
 * resampled by height, four rows a layer at most), interpolated across `axis` between the two
 * cells around `metres`; `cell` is the cell holding it (what the probe reads).
 */
export function verticalValues(value, grid, axis, metres) {
  const [, , nz] = grid.dimensions;
  const across = grid.dimensions[1 - axis];
  const sample = axisSample(gridAxis(grid, axis), metres);
  const uneven = Array.isArray(grid.levels);
  const rows = uneven ? Math.min(4 * nz, 1024) : nz;
  const top = gridHeight(grid);
  const values = new Float32Array(across * rows);
  const at = axis === 0 ? (cell, c, k) => value(cell, c, k) : (cell, c, k) => value(c, cell, k);
  for (let r = 0; r < rows; r++) {
    const k = uneven ? layerHolding(grid, (top * (r + 0.5)) / rows) : r;
    for (let c = 0; c < across; c++)
      values[c + across * r] = sampleValue(at(sample.lower, c, k), at(sample.upper, c, k), sample);
  }
  const cell = Math.min(grid.dimensions[axis] - 1, Math.floor(metres / grid.spacing[axis]));
  return {
    kind: 'vertical',
    axis,
    metres,
    values,
    width: across,
    height: rows,
    extent: [
      [0, across * grid.spacing[1 - axis]],
      [0, top],
    ],
    sample,
    cell: Math.max(0, cell),
  };
}

/** The layer whose span holds a height above the grid's bottom (uneven levels). */
function layerHolding(grid, metres) {
  const layer = heightToLayer(grid.levels, metres);
  return Math.min(grid.dimensions[2] - 1, Math.max(0, Math.floor(layer)));
}
