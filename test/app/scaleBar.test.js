import test from 'node:test';
import assert from 'node:assert/strict';
import { lengthLabel, metresPerPixel, scaleBar } from '../../src/app/scaleBar.js';

test('the bar is the longest 1, 2 or 5 × 10ⁿ metres that fits', () => {
  for (const [metres, max, want] of [
    [1, 120, 100],
    [1, 99, 50],
    [1, 49, 20],
    [1, 19.9, 10],
    [1, 200, 200],
    [0.25, 120, 20],
    [0.01, 120, 1],
    [0.004, 120, 0.2],
    [400, 120, 20000],
    [1000, 120, 100000],
  ]) {
    const bar = scaleBar(metres, max);
    assert.equal(bar.metres, want, `${metres} m/px, ${max} px`);
    assert.ok(bar.pixels <= max + 1e-9 && bar.pixels > max / 2.5, `${bar.pixels} px`);
    assert.ok(Math.abs(bar.pixels * metres - bar.metres) < 1e-9);
  }
  assert.equal(scaleBar(0, 120), null);
  assert.equal(scaleBar(Number.NaN, 120), null);
});

test('lengths are labelled in m, or km from 1000 m', () => {
  assert.equal(lengthLabel(500), '500 m');
  assert.equal(lengthLabel(0.5), '0.5 m');
  assert.equal(lengthLabel(2000), '2 km');
  assert.equal(lengthLabel(50000), '50 km');
});

test("a pixel's metres on the ground at the view's centre", () => {
  const fov = Math.PI / 2;
  // straight down from 100 m with a 90° view: 200 m across the smaller side
  const top = { eye: [0, 100, 0], target: [0, 20, 0] };
  assert.ok(Math.abs(metresPerPixel(top, fov, 800, 400) - 0.5) < 1e-9);
  // 45° down from 100 m up: the ground 141 m along the axis, whatever the target
  const oblique = { eye: [0, 100, 100], target: [0, 50, 50] };
  assert.ok(Math.abs(metresPerPixel(oblique, fov, 400, 400) - (2 * 100 * Math.SQRT2) / 400) < 1e-9);
  // looking over the horizon: at the target
  const up = { eye: [0, 10, 0], target: [0, 20, 100] };
  assert.ok(Math.abs(metresPerPixel(up, fov, 400, 400) - (2 * Math.hypot(10, 100)) / 400) < 1e-9);
});
