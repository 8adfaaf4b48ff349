// Camera moves of the navigation buttons, on plain { eye, target, up } cameras in the y-up world
// (pure: the page applies them to x3dom's viewpoint). Geographic north is -z there.
import { add, cross, length, normalise, scale, subtract as sub } from '../shared/vector3.js';

/** Moves the eye toward the target (factor < 1) or away from it (factor > 1). */
export function zoom(camera, factor) {
  return { ...camera, eye: add(camera.target, scale(sub(camera.eye, camera.target), factor)) };
}

/**
 * Slides eye and target together across the view: dx to the right, dy upward on screen, both as
 * fractions of the distance to the target.
 */
export function pan(camera, dx, dy) {
  const forward = normalise(sub(camera.target, camera.eye));
  const right = normalise(cross(forward, camera.up));
  const up = cross(right, forward);
  const shift = scale(add(scale(right, dx), scale(up, dy)), length(sub(camera.target, camera.eye)));
  return { eye: add(camera.eye, shift), target: add(camera.target, shift), up };
}

/**
 * Straight down on a box (world min and max corners) with north up on screen, far enough for
 * the box to fit a vertical field of view (radians) at an aspect ratio.
 */
export function topView(min, max, fieldOfView, aspect) {
  const centre = scale(add(min, max), 0.5);
  const halfWidth = (max[0] - min[0]) / 2;
  const halfDepth = Math.abs(max[2] - min[2]) / 2;
  const half = fieldOfView / 2;
  const distance =
    Math.max(halfDepth / Math.tan(half), halfWidth / (Math.tan(half) * aspect)) * 1.1;
  return {
    eye: [centre[0], max[1] + distance, centre[2]],
    target: [centre[0], max[1], centre[2]],
    up: [0, 0, -1],
  };
}

/**
 * The camera of a camera-to-world matrix (column-major 16 numbers, as x3dom's toGL()), its target
 * at `distance` in front.
 */
export function cameraFromMatrix(m, distance) {
  const eye = [m[12], m[13], m[14]];
  const back = normalise([m[8], m[9], m[10]]);
  const up = normalise([m[4], m[5], m[6]]);
  return { eye, target: sub(eye, scale(back, distance)), up };
}

/** The camera turned by `angle` (radians, counter-clockwise seen from above) about the vertical through its target. */
export function orbit({ eye, target, up }, angle) {
  const [dx, dz] = [eye[0] - target[0], eye[2] - target[2]];
  const [c, s] = [Math.cos(angle), Math.sin(angle)];
  // the world is y up: turning about y, x toward −z is counter-clockwise seen from above
  const turned = [target[0] + c * dx + s * dz, eye[1], target[2] - s * dx + c * dz];
  const upTurned = [c * up[0] + s * up[2], up[1], -s * up[0] + c * up[2]];
  return { eye: turned, target: [...target], up: upTurned };
}
