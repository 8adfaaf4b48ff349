// Where streamlines start, in voxel coordinates: a regular grid, seeded random points, a
// horizontal plane at a height (pedestrian level, 1.5–2 m, say), or an explicit list. Seeds in
// missing (building) voxels are dropped by placeStreamlines, never integrated.
import { seededRandom } from '../seededRandom.js';

/** About `count` seeds on a regular grid filling the volume (cells as even as the box allows). */
export function gridSeeds(dimensions, count) {
  const volume = dimensions[0] * dimensions[1] * dimensions[2];
  const cell = Math.cbrt(volume / Math.max(1, count));
  const per = dimensions.map((n) => Math.max(1, Math.round(n / cell)));
  const seeds = [];
  for (let k = 0; k < per[2]; k++)
    for (let j = 0; j < per[1]; j++)
      for (let i = 0; i < per[0]; i++)
        seeds.push([
          ((i + 0.5) / per[0]) * dimensions[0],
          ((j + 0.5) / per[1]) * dimensions[1],
          ((k + 0.5) / per[2]) * dimensions[2],
        ]);
  return seeds;
}

/** `count` uniformly random seeds from a seeded generator. */
export function randomSeeds(dimensions, count, seed = 1) {
  const next = seededRandom(seed);
  return Array.from({ length: count }, () => dimensions.map((n) => next() * n));
}

/** About `count` seeds on a regular grid over the horizontal plane at height z (voxels). */
export function planeSeeds(dimensions, count, z) {
  const cell = Math.sqrt((dimensions[0] * dimensions[1]) / Math.max(1, count));
  const across = Math.max(1, Math.round(dimensions[0] / cell));
  const down = Math.max(1, Math.round(dimensions[1] / cell));
  const seeds = [];
  for (let j = 0; j < down; j++)
    for (let i = 0; i < across; i++)
      seeds.push([((i + 0.5) / across) * dimensions[0], ((j + 0.5) / down) * dimensions[1], z]);
  return seeds;
}
