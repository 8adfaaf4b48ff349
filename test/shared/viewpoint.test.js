import test from 'node:test';
import assert from 'node:assert/strict';
import {
  geographicToWorld,
  lookAtOrientation,
  overviewViewpoint,
} from '../../src/shared/viewpoint.js';

/** Rotates v by an axis-angle (Rodrigues). */
function rotate([x, y, z, angle], v) {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const dot = x * v[0] + y * v[1] + z * v[2];
  const crossed = [y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]];
  return [0, 1, 2].map((n) => v[n] * c + crossed[n] * s + [x, y, z][n] * dot * (1 - c));
}
const close = (a, b) => a.every((value, n) => Math.abs(value - b[n]) < 1e-9);

test('geographic east, north, up become x, -z, y', () => {
  assert.deepEqual(geographicToWorld([1, 2, 3]), [1, 3, -2]);
});

test("the orientation turns the camera's -z toward the target and keeps +y up", () => {
  for (const [eye, target] of [
    [
      [0, 0, 10],
      [0, 0, 0],
    ],
    [
      [5, 7, -3],
      [1, 2, 3],
    ],
    [
      [0, 0, -10],
      [0, 0, 0],
    ],
    [
      [3, 10, 3],
      [0, 0, 0],
    ],
  ]) {
    const orientation = lookAtOrientation(eye, target);
    const forward = rotate(orientation, [0, 0, -1]);
    const want = target.map((value, n) => value - eye[n]);
    const length = Math.hypot(...want);
    assert.ok(
      close(
        forward,
        want.map((value) => value / length),
      ),
      `${eye} → ${target}: ${forward}`,
    );
    const up = rotate(orientation, [0, 1, 0]);
    assert.ok(up[1] > 0, 'up stays up');
    assert.ok(Math.abs(up[0] * forward[0] + up[1] * forward[1] + up[2] * forward[2]) < 1e-9);
  }
});

test('the overview looks at the box centre from the south-south-west, above it', () => {
  const view = overviewViewpoint([0, 0, 0], [1000, 1000, 100]);
  assert.ok(close(view.centre, [500, 50, -500]));
  const [x, y, z] = view.position;
  assert.ok(x > 500 && y > 50 && z > -500, 'east of, above and south of the centre');
  assert.ok(Math.abs(Math.hypot(x - 500, y - 50, z + 500) - view.distance) < 1e-6);
});
