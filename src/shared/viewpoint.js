// Camera placement shared by the pages and the tests. Geographic data is x east, y north, z up;
// X3D's world is y up, so pages put geographic content under a Transform turning z up into y up
// (rotation 1 0 0 -π/2: east stays +x, up becomes +y, north becomes -z, away from the default
// camera). These functions work in that world.

/** The X3D rotation (axis x, y, z, angle) of the Transform that turns z-up content y-up. */
export const GEOGRAPHIC_ROTATION = [1, 0, 0, -Math.PI / 2];

/** A geographic point (east, north, up) in the y-up world. */
export function geographicToWorld([east, north, up]) {
  return [east, up, -north];
}

const normalise = (v) => {
  const l = Math.hypot(...v);
  return v.map((x) => x / l);
};
const cross = (a, b) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

/**
 * The Viewpoint orientation (axis-angle) of a camera at `eye` looking at `target` with `up`
 * upward on screen: X3D cameras look down their local -z with +y up.
 */
export function lookAtOrientation(eye, target, up = [0, 1, 0]) {
  const back = normalise(eye.map((value, axis) => value - target[axis]));
  const right = normalise(cross(up, back));
  const top = cross(back, right);
  // rotation matrix with columns right, top, back; to axis-angle
  const m = [
    [right[0], top[0], back[0]],
    [right[1], top[1], back[1]],
    [right[2], top[2], back[2]],
  ];
  const trace = m[0][0] + m[1][1] + m[2][2];
  const angle = Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2)));
  if (angle < 1e-9) return [0, 0, 1, 0];
  if (Math.PI - angle < 1e-6) {
    // 180 degrees: the axis is the column of the largest diagonal entry of (m + I) / 2
    const n = [0, 1, 2].reduce((best, axis) => (m[axis][axis] > m[best][best] ? axis : best), 0);
    const axis = [0, 1, 2].map((row) =>
      row === n ? Math.sqrt((m[n][n] + 1) / 2) : m[row][n] / (2 * Math.sqrt((m[n][n] + 1) / 2)),
    );
    return [...normalise(axis), angle];
  }
  const axis = normalise([m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]]);
  return [...axis, angle];
}

/**
 * An oblique overview of a geographic box (min and max corners, metres): from azimuth
 * `azimuthDegrees` (clockwise from south, toward east) and `elevationDegrees` above the horizon,
 * far enough for the bounding sphere to fit the vertical field of view. The standard bench view of
 * ../shared/bench/peers/view.js is (30, 35, 45°).
 * @returns {{ position: number[], orientation: number[], centre: number[], fieldOfView: number }} in the y-up world
 */
export function overviewViewpoint(
  min,
  max,
  aspect = 4 / 3,
  azimuthDegrees = 30,
  elevationDegrees = 35,
  fovDegrees = 45,
) {
  const centre = min.map((value, axis) => (value + max[axis]) / 2);
  const radius = Math.hypot(...max.map((value, axis) => value - min[axis])) / 2;
  const half = (fovDegrees / 2) * (Math.PI / 180);
  const fit = aspect < 1 ? Math.atan(Math.tan(half) * aspect) : half;
  const distance = radius / Math.sin(fit);
  const az = (azimuthDegrees * Math.PI) / 180;
  const el = (elevationDegrees * Math.PI) / 180;
  const direction = [Math.sin(az) * Math.cos(el), -Math.cos(az) * Math.cos(el), Math.sin(el)];
  const eye = centre.map((value, axis) => value + distance * direction[axis]);
  const position = geographicToWorld(eye);
  const target = geographicToWorld(centre);
  // x3dom's fieldOfView is the smaller of the two view angles
  const smaller = aspect < 1 ? 2 * Math.atan(Math.tan(half) * aspect) : 2 * half;
  return {
    position,
    orientation: lookAtOrientation(position, target),
    centre: target,
    fieldOfView: smaller,
    distance,
  };
}
