// Where a section plane cuts the grid along the axis it is normal to: which two cells (layers
// for a horizontal section, columns or rows for a vertical one) it lies between, and how a value
// at the plane follows from theirs. A cell's value stands for its centre, so a plane between two
// centres is interpolated linearly between them (uneven layers by their own heights); below the
// first centre or above the last there is nothing to interpolate with, and the outer cell's value
// is used as it is, which the section then says. Where one of the two cells is missing (a
// building), the other's value is used only where the plane passes through that cell itself (the
// air just above a roof), else the plane is inside the building and the value is missing.
import { levelFaces } from './levels.js';

/**
 * The centres and faces (metres from the grid's origin, low to high) of the grid's cells along
 * `axis` (0 x, 1 y, 2 up; uneven layers from grid.levels).
 * @returns {{ centres: Float64Array, faces: Float64Array }}
 */
export function gridAxis(grid, axis) {
  if (axis === 2 && Array.isArray(grid.levels))
    return { centres: Float64Array.from(grid.levels), faces: levelFaces(grid.levels) };
  const count = grid.dimensions[axis];
  const step = grid.spacing[axis];
  return {
    centres: Float64Array.from({ length: count }, (_, k) => (k + 0.5) * step),
    faces: Float64Array.from({ length: count + 1 }, (_, k) => k * step),
  };
}

/**
 * The sample of a plane at `metres` along an axis ({ centres, faces }, gridAxis's):
 *   lower, upper  the two cells it lies between (equal outside the centres, or at one)
 *   weight        the upper cell's share, 0..1
 *   rule          'centre' (at a cell's centre), 'between' (two centres), 'below' (under the
 *                 first centre: the first cell as it is), 'above' (over the last: the last cell)
 *   metres, centres ([lower's, upper's]) and faces (each cell's [low, high] face)
 */
export function axisSample({ centres, faces }, metres) {
  const n = centres.length;
  const at = (lower, upper, weight, rule) => ({
    metres,
    lower,
    upper,
    weight,
    rule,
    centres: [centres[lower], centres[upper]],
    faces: [
      [faces[lower], faces[lower + 1]],
      [faces[upper], faces[upper + 1]],
    ],
  });
  if (metres < centres[0]) return at(0, 0, 0, 'below');
  if (metres > centres[n - 1]) return at(n - 1, n - 1, 0, 'above');
  let k = 0;
  while (k < n - 1 && centres[k + 1] <= metres) k++;
  // (1e-9 m: a height typed as the centre it is, whatever the float rounding of the levels)
  if (Math.abs(metres - centres[k]) < 1e-9 || k === n - 1) return at(k, k, 0, 'centre');
  return at(k, k + 1, (metres - centres[k]) / (centres[k + 1] - centres[k]), 'between');
}

/**
 * The value at the plane from the two cells' values (NaN missing), by `sample`'s rule: linear
 * between two values; where one is missing, the other if the plane lies in that cell's span,
 * else missing.
 */
export function sampleValue(lowerValue, upperValue, { weight, metres, faces }) {
  const lowerIn = !Number.isNaN(lowerValue);
  const upperIn = !Number.isNaN(upperValue);
  if (lowerIn && upperIn) return lowerValue + weight * (upperValue - lowerValue);
  if (lowerIn && metres <= faces[0][1]) return lowerValue;
  if (upperIn && metres >= faces[1][0]) return upperValue;
  return NaN;
}

/**
 * What a sample draws, in words for a legend: "interpolated from 2 and 6 m", "the lowest layer,
 * centre 2 m", "a layer's centre" (`cells` names them: 'layer', or 'cell' across x or y).
 */
export function sampleText({ rule, centres }, cells = 'layer') {
  const metres = (value) => `${Number(value.toFixed(2))} m`;
  const [first, last] = cells === 'layer' ? ['lowest', 'top'] : ['first', 'last'];
  if (rule === 'between')
    return `interpolated from ${Number(centres[0].toFixed(2))} and ${metres(centres[1])}`;
  if (rule === 'below') return `the ${first} ${cells}, centre ${metres(centres[0])}`;
  if (rule === 'above') return `the ${last} ${cells}, centre ${metres(centres[0])}`;
  return `a ${cells}'s centre`;
}
