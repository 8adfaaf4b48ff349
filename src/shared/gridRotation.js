// A grid turned on the map (PALM's rotation_angle): its y axis points `rotation` degrees
// clockwise from north, about its origin. These turn offsets from the origin between the map
// (east, north) and the grid's frame (x, y); heights are the same in both.

const RADIANS = Math.PI / 180;

/** Map offsets [east, north] from the grid origin as grid-frame [x, y]. */
export function toGridFrame([east, north], rotation) {
  const c = Math.cos(rotation * RADIANS);
  const s = Math.sin(rotation * RADIANS);
  return [east * c - north * s, east * s + north * c];
}

/** Grid-frame offsets [x, y] from the grid origin as map [east, north]. */
export function fromGridFrame([x, y], rotation) {
  const c = Math.cos(rotation * RADIANS);
  const s = Math.sin(rotation * RADIANS);
  return [x * c + y * s, -x * s + y * c];
}

/**
 * A point or direction of the scene's y-up world as grid-frame metres [x, y, up]: undo the scene's
 * z-up turn (viewpoint.js), then the grid's rotation, then the view's vertical exaggeration (the
 * world's heights are `exaggerate` times the grid's). The probe and the section drag read the
 * pointer's ray through it.
 */
export function worldToGrid([x, y, z], rotation, exaggerate = 1) {
  const [gx, gy] = rotation ? toGridFrame([x, -z], rotation) : [x, -z];
  return [gx, gy, y / exaggerate];
}
