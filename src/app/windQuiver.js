// The wind on the horizontal section as a quiver (matplotlib's quiver with its quiverkey): an
// arrow every few cells, so that they stand about `pixels` apart on the map whatever the grid,
// each the wind of the cell under its tail's centre (cells inside buildings have none), its
// length proportional to the speed in the section's plane (u east, v north in the grid's frame),
// scaled so that the fastest arrow spans about the distance between arrows, and a reference
// arrow of a round speed to read them by.
import { niceTicks } from './legend.js';

/**
 * @param {Float32Array} u the section's east component, i + nx j (j = 0 the southern row; NaN
 *   missing), m/s
 * @param {Float32Array} v its north component
 * @param {object} grid size [nx, ny] (cells), spacing [dx, dy] (metres), mapWidth (pixels the
 *   map is wide), pixels (the distance wanted between arrows, pixels; 18)
 * @returns {{ arrows: { x: number, y: number, u: number, v: number, speed: number }[],
 *   stride: number, metresPerSpeed: number, reference: number }} arrows at cell centres
 *   (metres), the cells between them, the arrows' metres per m/s and the reference speed (m/s;
 *   0 when the air is still or absent)
 */
export function windQuiver(u, v, { size, spacing, mapWidth, pixels = 18 }) {
  const [nx, ny] = size;
  const [dx, dy] = spacing;
  const across = Math.max(1, Math.floor(mapWidth / pixels));
  const stride = Math.max(1, Math.ceil(nx / across));
  const arrows = [];
  for (let j = Math.floor(stride / 2); j < ny; j += stride)
    for (let i = Math.floor(stride / 2); i < nx; i += stride) {
      const [east, north] = [u[i + nx * j], v[i + nx * j]];
      if (!Number.isFinite(east) || !Number.isFinite(north)) continue;
      arrows.push({
        x: (i + 0.5) * dx,
        y: (j + 0.5) * dy,
        u: east,
        v: north,
        speed: Math.hypot(east, north),
      });
    }
  const fastest = arrows.reduce((most, arrow) => Math.max(most, arrow.speed), 0);
  if (!(fastest > 0)) return { arrows, stride, metresPerSpeed: 0, reference: 0 };
  const metresPerSpeed = (0.9 * stride * Math.min(dx, dy)) / fastest;
  return { arrows, stride, metresPerSpeed, reference: referenceSpeed(fastest) };
}

/** A round speed (1, 2 or 5 × 10^n) at most the fastest, near it: the reference arrow's. */
export function referenceSpeed(fastest) {
  const round = niceTicks(0, fastest, 2).filter((value) => value > 0 && value <= fastest);
  return round.at(-1) ?? Number(fastest.toPrecision(1));
}
