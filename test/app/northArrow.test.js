import test from 'node:test';
import assert from 'node:assert/strict';
import { northAngle } from '../../src/app/northArrow.js';
import { topView } from '../../src/app/cameraMoves.js';
import { overviewViewpoint } from '../../src/shared/viewpoint.js';

const degrees = (radians) => (radians * 180) / Math.PI;
const near = (a, b) => Math.abs(a - b) < 1e-6;

test('the top view has north straight up', () => {
  const top = topView([0, 0, -100], [100, 50, 0], Math.PI / 4, 4 / 3);
  assert.ok(near(northAngle(top), 0));
});

test('the arrow turns with the camera: east up puts north on the left, south up down', () => {
  const down = { eye: [0, 100, 0], target: [0, 0, 0] };
  // up on screen toward east (+x): north (−z) runs to the left
  assert.ok(near(degrees(northAngle({ ...down, up: [1, 0, 0] })), -90));
  assert.ok(near(degrees(northAngle({ ...down, up: [-1, 0, 0] })), 90));
  assert.ok(near(Math.abs(degrees(northAngle({ ...down, up: [0, 0, 1] }))), 180));
});

test('the overview, from south of south-east, has north up and to the right', () => {
  const view = overviewViewpoint([0, 0, 0], [100, 100, 50], 4 / 3);
  const camera = { eye: view.position, target: view.centre, up: [0, 1, 0] };
  // 30° east of the view's heading, foreshortened by the 35° elevation: atan(tan 30° / sin 35°)
  const want = degrees(Math.atan(Math.tan(Math.PI / 6) / Math.sin((35 * Math.PI) / 180)));
  assert.ok(near(degrees(northAngle(camera)), want), `${degrees(northAngle(camera))}`);
});

test('looking due north along the ground, north is up', () => {
  assert.equal(northAngle({ eye: [0, 0, 0], target: [0, 0, -10], up: [0, 1, 0] }), 0);
});
