// The north arrow over the 3D view: which way map north runs on the screen at the view's centre.
// The scene's world has north along −z (viewpoint.js), and the grid frame is turned in it by the
// grid's rotation (sceneMarkup.js), so the world's north is the map's whatever the grid's turn:
// the arrow turns with the camera, and a turned grid is seen turned under it.
import { cross, dot, length, normalise, subtract } from '../shared/vector3.js';

const NORTH = [0, 0, -1];

/**
 * The screen angle of north at the view's centre: radians clockwise from straight up on the
 * screen (0 in the top view with north up, π/2 when north runs to the right). At the centre a
 * direction's picture runs along its parts on the camera's right and up; when north runs along
 * the view (a camera looking due north along the ground), up.
 * @param {{ eye: number[], target: number[], up: number[] }} camera in the y-up world
 * @returns {number} radians
 */
export function northAngle({ eye, target, up }) {
  const forward = normalise(subtract(target, eye));
  const right = normalise(cross(forward, up));
  const top = cross(right, forward);
  const [x, y] = [dot(NORTH, right), dot(NORTH, top)];
  return length([x, y, 0]) < 1e-6 ? 0 : Math.atan2(x, y);
}
