// The probe's march: what a ray through a volume shows first, computed from the data (the voxel
// codes and the transfer function's opacity), not from pixels, so the value it reports is the
// voxel's own whatever the colours. The ray is marched in the grid's frame (metres east, north,
// up from the grid origin) in short steps; at each step the voxel it is in adds the opacity the
// transfer function gives its code over that length, front to back as the ray caster composites,
// and the answer is one of three rules, said in `rule`:
//   'opacity'  the first voxel at which the accumulated opacity passes the threshold (0.5:
//              half-way to opaque, where a feature starts to dominate the pixel);
//   'ground'   else, where the ray meets the ground (z = 0) inside the grid, in front of
//              anything else: that point and the grid cell above it (the caller reads the lowest
//              air there: a click on a street under a clear volume is the street's air); or
//              outside the grid where the ray crossed no voxel with a value (cell null);
//   'first'    else (a ray to the sky, or on to the ground beyond the grid), the first voxel
//              with a value along it: the faint volume is what the pixel shows.
// Uneven layers are found by their heights. A building or a section in front (`maxMetres`) ends
// the march: nothing past it is seen.
import { heightToLayer, gridHeight } from './levels.js';

export const PROBE_THRESHOLD = 0.5;

/**
 * @param {Uint8Array | ((i: number, j: number, k: number) => number)} codes one code per voxel,
 *   i + nx (j + ny k), or a voxel's code (a frame read brick by brick); 0 is missing (never
 *   visible)
 * @param {{ dimensions: number[], spacing: number[], levels?: number[] }} grid
 * @param {number[]} start the ray's start, grid metres
 * @param {number[]} direction its direction (any length)
 * @param {(code: number) => number} opacity the opacity of one voxel's length of a code (0..1)
 * @param {{ threshold?: number, stepVoxels?: number, maxMetres?: number }} [options] maxMetres:
 *   where the ray ends (a building in front), from the start along the unit direction
 * @returns {{ rule: 'opacity' | 'first', voxel: number[], position: number[], code: number,
 *   distance: number } | { rule: 'ground', position: number[], cell: number[] | null,
 *   distance: number } | null} distance: metres from the start; null when the ray meets nothing
 *   before maxMetres
 */
export function probeRay(codes, grid, start, direction, opacity, options = {}) {
  const { threshold = PROBE_THRESHOLD, stepVoxels = 0.25, maxMetres = Infinity } = options;
  const length = Math.hypot(...direction);
  const unit = direction.map((value) => value / length);
  const march = marchRay(codes, grid, start, unit, opacity, { threshold, stepVoxels, maxMetres });
  if (march.hit) return { rule: 'opacity', ...march.hit };
  const ground = groundPoint(start, unit);
  if (ground && ground.distance <= maxMetres) {
    const [nx, ny] = grid.dimensions;
    const [i, j] = [0, 1].map((axis) => Math.floor(ground.position[axis] / grid.spacing[axis]));
    const inside = i >= 0 && j >= 0 && i < nx && j < ny;
    if (inside || !march.first) return { rule: 'ground', ...ground, cell: inside ? [i, j] : null };
  }
  return march.first ? { rule: 'first', ...march.first } : null;
}

/**
 * Marches the ray through the grid's box up to maxMetres: `hit`, the sample where the opacity
 * passes the threshold, and `first`, the first sample in a voxel with a value (each null if none).
 */
function marchRay(codes, grid, start, unit, opacity, { threshold, stepVoxels, maxMetres }) {
  const [nx, ny, nz] = grid.dimensions;
  const codeAt = typeof codes === 'function' ? codes : (i, j, k) => codes[i + nx * (j + ny * k)];
  const size = [nx * grid.spacing[0], ny * grid.spacing[1], gridHeight(grid)];
  const [enter, leave] = boxSpan(start, unit, size);
  const found = { hit: null, first: null };
  if (!(leave > enter)) return found;
  const step = stepVoxels * Math.min(...grid.spacing);
  const levels = Array.isArray(grid.levels) ? grid.levels : null;
  const layer = (z) => (levels ? heightToLayer(levels, z) : z / grid.spacing[2]);
  let transparent = 1;
  for (let distance = enter + step / 2; distance < Math.min(leave, maxMetres); distance += step) {
    const position = start.map((value, axis) => value + unit[axis] * distance);
    const voxel = [
      Math.min(nx - 1, Math.floor(position[0] / grid.spacing[0])),
      Math.min(ny - 1, Math.floor(position[1] / grid.spacing[1])),
      Math.min(nz - 1, Math.floor(layer(position[2]))),
    ];
    if (voxel.some((value) => value < 0)) continue;
    const code = codeAt(...voxel);
    if (code === 0) continue;
    found.first ??= { voxel, position, code, distance };
    // this step's share of a voxel's length, in voxels of the cell it crosses
    const alpha = opacity(code);
    transparent *= Math.pow(1 - Math.min(1, alpha), step / cellLength(grid, unit));
    if (1 - transparent >= threshold) {
      found.hit = { voxel, position, code, distance };
      return found;
    }
  }
  return found;
}

/** Where a ray (unit direction) going down meets z = 0, and how far along it: or null. */
export function groundPoint(start, unit) {
  if (!(unit[2] < 0) || start[2] < 0) return null;
  const distance = -start[2] / unit[2];
  return { position: [start[0] + unit[0] * distance, start[1] + unit[1] * distance, 0], distance };
}

/** The entry and exit distances of a ray (unit direction) through the box [0, size]. */
function boxSpan(start, unit, size) {
  let enter = 0;
  let leave = Infinity;
  for (let axis = 0; axis < 3; axis++) {
    if (Math.abs(unit[axis]) < 1e-12) {
      if (start[axis] < 0 || start[axis] > size[axis]) return [1, 0];
      continue;
    }
    const a = (0 - start[axis]) / unit[axis];
    const b = (size[axis] - start[axis]) / unit[axis];
    enter = Math.max(enter, Math.min(a, b));
    leave = Math.min(leave, Math.max(a, b));
  }
  return [enter, leave];
}

/**
 * The length of a voxel along the ray's direction (metres), as the ray caster measures its steps
 * (in voxels of the grid's spacing; uneven layers by their mean thickness, as it does).
 */
function cellLength(grid, unit) {
  return 1 / Math.hypot(...unit.map((value, axis) => value / grid.spacing[axis]));
}
