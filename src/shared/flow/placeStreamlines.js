// Evenly spaced streamlines in the spirit of Jobard and Lefer (1997), in 3D: a line is only
// started at a seed at least `separation` voxels from every line already placed, and it stops
// where it comes closer than `separation × testRatio` to another; each line placed offers new
// seeds at `separation` beside it (across the flow, and above unless asked not to), tried before the remaining given
// seeds, so that the lines fill the space evenly instead of bunching where the seeds happen to be.
import { traceStreamline } from './integrate.js';

/** Points in cubic cells of a given size, for "is any point within d of p" queries. */
export class PointGrid {
  constructor(cell) {
    this.cell = cell;
    this.cells = new Map();
  }

  key(i, j, k) {
    return `${i},${j},${k}`;
  }

  add(point) {
    const [i, j, k] = point.map((value) => Math.floor(value / this.cell));
    const key = this.key(i, j, k);
    if (!this.cells.has(key)) this.cells.set(key, []);
    this.cells.get(key).push(point);
  }

  near(point, distance) {
    const reach = Math.ceil(distance / this.cell);
    const [ci, cj, ck] = point.map((value) => Math.floor(value / this.cell));
    const squared = distance * distance;
    for (let k = ck - reach; k <= ck + reach; k++)
      for (let j = cj - reach; j <= cj + reach; j++)
        for (let i = ci - reach; i <= ci + reach; i++) {
          const points = this.cells.get(this.key(i, j, k));
          if (!points) continue;
          for (const other of points) {
            const dx = other[0] - point[0];
            const dy = other[1] - point[1];
            const dz = other[2] - point[2];
            if (dx * dx + dy * dy + dz * dz < squared) return true;
          }
        }
    return false;
  }
}

/**
 * @param {VectorField} field
 * @param {number[][]} seeds candidate seeds (voxel coordinates), tried in order
 * @param {object} options separation (voxels, default 6), testRatio (0.5), minPoints (4),
 *   maxLines (400), neighbours (offer seeds beside placed lines, default true), above (offer
 *   them above the lines too, filling the volume; false keeps a seeding plane's layer), and the trace
 *   options (step, maxLength, direction, stagnation)
 * @returns {{ lines, tried, inBuildings, outside }} lines as traceStreamline returns them
 */
export function placeStreamlines(field, seeds, options = {}) {
  const {
    separation = 6,
    testRatio = 0.5,
    minPoints = 4,
    maxLines = 400,
    neighbours = true,
    above = true,
    ...trace
  } = options;
  const step = trace.step ?? 0.5;
  const grid = new PointGrid(separation);
  const lines = [];
  const beside = [];
  let next = 0;
  let tried = 0;
  let inBuildings = 0;
  let outside = 0;
  // seeds beside placed lines first; `given` marks the caller's seeds, which the counts are about
  const nextSeed = () =>
    beside.length
      ? { seed: beside.shift(), given: false }
      : next < seeds.length
        ? { seed: seeds[next++], given: true }
        : null;
  for (let candidate = nextSeed(); candidate && lines.length < maxLines; candidate = nextSeed()) {
    const { seed, given } = candidate;
    if (given) tried++;
    if (!field.inside(seed)) {
      if (given) outside++;
      continue;
    }
    if (!field.sample(seed)) {
      if (given) inBuildings++;
      continue;
    }
    if (grid.near(seed, separation)) continue;
    const line = traceStreamline(field, seed, {
      ...trace,
      stop: (point) => grid.near(point, separation * testRatio),
    });
    if (line.points.length < minPoints) continue;
    lines.push(line);
    for (const point of line.points) grid.add(point);
    if (!neighbours) continue;
    // new seeds beside the line, every `separation` along it: across the flow (horizontally)
    // on both sides, and above
    const stride = Math.max(1, Math.round(separation / step));
    for (let n = 0; n + 1 < line.points.length; n += stride) {
      const [a, b] = [line.points[n], line.points[n + 1]];
      const tangent = [b[0] - a[0], b[1] - a[1]];
      const length = Math.hypot(...tangent) || 1;
      const across = [-tangent[1] / length, tangent[0] / length];
      for (const side of [1, -1])
        beside.push([
          a[0] + side * separation * across[0],
          a[1] + side * separation * across[1],
          a[2],
        ]);
      if (above) beside.push([a[0], a[1], a[2] + separation]);
    }
  }
  return { lines, tried, inBuildings, outside };
}
