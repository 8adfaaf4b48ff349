// The probe's result as the lines the panel shows: what was hit and by which rule, the value to
// the precision the data has (src/shared/valueFormat.js), where it is in metres (grid x, y and
// the height above the ground) and, with a CRS, on the map, and the frame's time. Pure, so the
// words are tested in Node; voxel indices stay in the result for tools, not in the text.
import { formatMeasured } from '../shared/valueFormat.js';
import { fromGridFrame } from '../shared/gridRotation.js';

// what each rule of the probe means (src/shared/probeRay.js, probePanel.js)
const RULES = {
  opacity: 'where the volume becomes 50 % opaque along the ray',
  ground: 'the lowest air above the ground where the ray meets it',
  first: 'the first voxel along the ray (nowhere 50 % opaque)',
};

/**
 * @param {object | null} result a probe's result (probePanel.js): kind 'volume', 'section',
 *   'building' or 'ground', with position (grid metres) and time
 * @param {object} dataset the dataset (its grid's origin, CRS and rotation)
 * @returns {string[]}
 */
export function probeLines(result, dataset) {
  if (!result)
    return ['Nothing there: the ray meets no building, section, volume or ground in view.'];
  const lines = [...whatLines(result), `at ${positionLabel(result.position)}`];
  const map = mapCoordinates(result.position, dataset.grid);
  if (map) lines.push(`map ${map.map((v) => v.toFixed(1)).join(', ')} (${dataset.grid.crs})`);
  lines.push(result.time);
  return lines;
}

/** A position in grid metres as words: "x 10.0 m, y 14.0 m, 3.0 m above the ground". */
export function positionLabel([x, y, z]) {
  return `x ${x.toFixed(1)} m, y ${y.toFixed(1)} m, ${z.toFixed(1)} m above the ground`;
}

/** A value with its units and, decoded from codes, their step: "278.01 K (8-bit, step 0.012)". */
export function valueLabel({ value, units, quantum }) {
  const text = `${formatMeasured(value, quantum)} ${units ?? ''}`.trim();
  return quantum === null || quantum === undefined
    ? text
    : `${text} (8-bit codes, step ${formatMeasured(quantum)})`;
}

/** The map coordinates (grid origin + the position turned north up) where the grid has a CRS. */
export function mapCoordinates([x, y, z], grid) {
  if (!grid.crs) return null;
  const [east, north] = grid.rotation ? fromGridFrame([x, y], grid.rotation) : [x, y];
  return [grid.origin[0] + east, grid.origin[1] + north, grid.origin[2] + z];
}

function whatLines(result) {
  if (result.kind === 'building') {
    const high = result.height !== null && result.height !== undefined;
    return [`building ${result.id ?? '(no id)'}${high ? `, ${result.height} m high` : ''}`];
  }
  if (result.kind === 'ground') return ['the ground (the volume has no value above it here)'];
  const value = `${result.variable} = ${valueLabel(result)}`;
  if (result.kind === 'section') {
    // (a vertical section is across x, axis 0, or y, 1)
    const axis = result.section === 'horizontal' ? 2 : result.axis;
    const where =
      axis === 2
        ? `the horizontal section at ${result.position[2].toFixed(1)} m`
        : `the vertical section at ${'xy'[axis]} = ${result.position[axis].toFixed(1)} m`;
    return [value, `on ${where}`];
  }
  return [value, RULES[result.rule] ?? ''];
}
