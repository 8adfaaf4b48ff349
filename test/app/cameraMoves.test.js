import test from 'node:test';
import assert from 'node:assert/strict';
import { cameraFromMatrix, orbit, pan, topView, zoom } from '../../src/app/cameraMoves.js';

const close = (actual, expected, message) =>
  expected.forEach((v, i) => assert.ok(Math.abs(actual[i] - v) < 1e-9, `${message}: ${actual}`));

const camera = { eye: [0, 0, 10], target: [0, 0, 0], up: [0, 1, 0] };

test('zoom moves the eye along the line of sight, keeping the target', () => {
  close(zoom(camera, 0.5).eye, [0, 0, 5], 'in');
  close(zoom(camera, 2).eye, [0, 0, 20], 'out');
  close(zoom(camera, 0.5).target, [0, 0, 0], 'target');
});

test('pan slides eye and target across the screen', () => {
  const moved = pan(camera, 0.1, -0.2);
  close(moved.eye, [1, -2, 10], 'eye');
  close(moved.target, [1, -2, 0], 'target');
});

test('the top view looks straight down with north (-z) up, the whole box in view', () => {
  const view = topView([0, 0, -1000], [1000, 100, 0], Math.PI / 4, 4 / 3);
  close(view.target, [500, 100, -500], 'target on the top of the box');
  assert.ok(view.eye[1] > 100 + 500 / Math.tan(Math.PI / 8), 'high enough for the box');
  close(view.up, [0, 0, -1], 'north up');
});

test('a camera-to-world matrix gives the camera back', () => {
  // a camera at (1, 2, 3) looking down -z with +y up: identity rotation
  const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1];
  const back = cameraFromMatrix(m, 5);
  close(back.eye, [1, 2, 3], 'eye');
  close(back.target, [1, 2, -2], 'target');
  close(back.up, [0, 1, 0], 'up');
});

test('an orbit turns the eye about the vertical through the target, its height kept', () => {
  const oblique = { eye: [10, 5, 0], target: [0, 0, 0], up: [-0.4, 0.9, 0] };
  const quarter = orbit(oblique, Math.PI / 2);
  // seen from above (y up), counter-clockwise: east (+x) goes to north (−z)
  close(quarter.eye, [0, 5, -10], 'eye');
  close(quarter.target, [0, 0, 0], 'target');
  close(quarter.up, [0, 0.9, 0.4], 'up turned with it');
  close(orbit(oblique, 2 * Math.PI).eye, oblique.eye, 'a whole turn comes back');
});
