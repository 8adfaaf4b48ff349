// Streamline integration: classical RK4 in voxel space along the unit direction of the
// trilinear wind (so the step is a length in voxels, whatever the speed), forward, backward or
// both ways. A line stops at a missing (building) voxel, at the edge of the grid, where the wind
// stagnates (too slow, or turning back within a step), at its maximum length, or when
// `stop(point)` says so (evenly spaced placement).
import { addScaled as add } from '../vector3.js';

export const STOP = Object.freeze({
  EDGE: 'edge',
  MISSING: 'missing',
  STAGNANT: 'stagnant',
  LENGTH: 'length',
  NEAR: 'near another line',
});

/** The unit direction (voxel space) and speed (m/s) of the wind at a point, or a stop reason. */
function direction(field, point, sign, stagnation) {
  if (!field.inside(point)) return { stop: STOP.EDGE };
  const sample = field.sample(point);
  if (!sample) return { stop: STOP.MISSING };
  const [x, y, z] = sample.voxels;
  const length = Math.hypot(x, y, z);
  const speed = Math.hypot(...sample.metres);
  if (speed <= stagnation || length === 0) return { stop: STOP.STAGNANT };
  const s = sign / length;
  return { vector: [x * s, y * s, z * s], speed };
}

/**
 * One way from a seed: { points, speeds, stop }, points in voxel coordinates.
 * @param {object} options step (voxels), maxLength (voxels), sign (+1 forward, -1 backward),
 *   stagnation (m/s), stop(point) → true to end the line there
 */
export function traceOneWay(field, seed, options) {
  const { step = 0.5, maxLength = 500, sign = 1, stagnation = 1e-3, stop = null } = options;
  const points = [];
  const speeds = [];
  let point = seed;
  let here = direction(field, point, sign, stagnation);
  if (here.stop) return { points, speeds, stop: here.stop };
  points.push(point);
  speeds.push(here.speed);
  for (let travelled = 0; travelled + step <= maxLength + 1e-9; travelled += step) {
    const k1 = here.vector;
    const b = direction(field, add(point, k1, step / 2), sign, stagnation);
    if (b.stop) return { points, speeds, stop: b.stop };
    const c = direction(field, add(point, b.vector, step / 2), sign, stagnation);
    if (c.stop) return { points, speeds, stop: c.stop };
    const d = direction(field, add(point, c.vector, step), sign, stagnation);
    if (d.stop) return { points, speeds, stop: d.stop };
    const next = [0, 1, 2].map(
      (axis) =>
        point[axis] +
        (step / 6) * (k1[axis] + 2 * b.vector[axis] + 2 * c.vector[axis] + d.vector[axis]),
    );
    const previous = here.vector;
    here = direction(field, next, sign, stagnation);
    if (here.stop) return { points, speeds, stop: here.stop };
    // the flow turning back on itself within a step: a stagnation point the line would otherwise
    // rattle about
    const turn =
      previous[0] * here.vector[0] + previous[1] * here.vector[1] + previous[2] * here.vector[2];
    if (turn < -0.5) return { points, speeds, stop: STOP.STAGNANT };
    if (stop?.(next)) return { points, speeds, stop: STOP.NEAR };
    point = next;
    points.push(point);
    speeds.push(here.speed);
  }
  return { points, speeds, stop: STOP.LENGTH };
}

/**
 * A streamline through a seed: { points, speeds, stops: [backward, forward] }, points ordered
 * along the flow. direction: 'forward', 'backward' or 'both' (maxLength each way).
 */
export function traceStreamline(field, seed, options = {}) {
  const way = options.direction ?? 'both';
  const forward = way === 'backward' ? null : traceOneWay(field, seed, { ...options, sign: 1 });
  const backward = way === 'forward' ? null : traceOneWay(field, seed, { ...options, sign: -1 });
  if (!backward)
    return { points: forward.points, speeds: forward.speeds, stops: [null, forward.stop] };
  const back = {
    points: backward.points.slice().reverse(),
    speeds: backward.speeds.slice().reverse(),
  };
  if (!forward) return { ...back, stops: [backward.stop, null] };
  // the seed is the first point of both halves: keep it once
  return {
    points: [...back.points, ...forward.points.slice(back.points.length ? 1 : 0)],
    speeds: [...back.speeds, ...forward.speeds.slice(back.speeds.length ? 1 : 0)],
    stops: [backward.stop, forward.stop],
  };
}
