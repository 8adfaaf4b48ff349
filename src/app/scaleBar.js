// The scale bar over the 3D view: how many metres a pixel spans at the view's centre, and the
// round length (1, 2 or 5 × 10ⁿ m) a bar of at most so many pixels stands for. A perspective view
// has no one scale, so the bar is true where the view's centre meets the ground (or, looking
// over the horizon, at the camera's target), as a map's is at its centre. Heights do not enter:
// the vertical exaggeration stretches only the world's y, which the ground's metres lie across.
import { length, normalise, subtract } from '../shared/vector3.js';

const NICE = [5, 2, 1];

/**
 * The metres one pixel spans at the view's centre: on the ground (the world's y = 0) where the
 * view's axis meets it, else at the camera's target.
 * @param {{ eye: number[], target: number[] }} camera in the y-up world
 * @param {number} fieldOfView radians, x3dom's: the smaller of the two view angles
 * @param {number} width the drawing's width in pixels
 * @param {number} height its height
 * @returns {number} metres per pixel
 */
export function metresPerPixel({ eye, target }, fieldOfView, width, height) {
  const toTarget = subtract(target, eye);
  const forward = normalise(toTarget);
  // along the axis to the ground: eye.y / -forward.y when it looks down on it from above
  const depth = forward[1] < -1e-6 && eye[1] > 0 ? eye[1] / -forward[1] : length(toTarget);
  return (2 * depth * Math.tan(fieldOfView / 2)) / Math.max(1, Math.min(width, height));
}

/**
 * The longest round length (1, 2 or 5 × 10ⁿ metres) a bar of at most `maxPixels` shows.
 * @param {number} metres metres per pixel (metresPerPixel)
 * @param {number} maxPixels the longest the bar may be
 * @returns {{ metres: number, pixels: number, label: string }|null} null for a scale that is no
 *   number (a camera on the ground)
 */
export function scaleBar(metres, maxPixels) {
  const longest = metres * maxPixels;
  if (!(longest > 0) || !Number.isFinite(longest)) return null;
  const power = Math.floor(Math.log10(longest));
  for (const exponent of [power, power - 1]) {
    for (const mantissa of NICE) {
      // toPrecision: 5 × 10⁻¹ is 0.5, not 0.5000000000000001
      const length = Number((mantissa * 10 ** exponent).toPrecision(1));
      if (length <= longest * (1 + 1e-9))
        return { metres: length, pixels: length / metres, label: lengthLabel(length) };
    }
  }
  return null;
}

/** "500 m", "2 km", "0.5 m". */
export function lengthLabel(metres) {
  return metres >= 1000 ? `${metres / 1000} km` : `${metres} m`;
}
