// The wind's arrows on the section map (src/app/windQuiver.js, quiverSvg.js): one every few cells
// so that they stand about 18 pixels apart, none in a building, scaled so that the fastest spans
// about the distance between arrows, a round reference speed, and arrows pointing downwind.
import test from 'node:test';
import assert from 'node:assert/strict';
import { referenceSpeed, windQuiver } from '../../src/app/windQuiver.js';
import { arrowPath } from '../../src/app/quiverSvg.js';

test('arrows every few cells at the cells’ centres, none where the wind is missing', () => {
  const [nx, ny] = [100, 50];
  const u = new Float32Array(nx * ny).fill(3);
  const v = new Float32Array(nx * ny).fill(-4);
  // a building at the first arrow's cell
  u[2 + nx * 2] = NaN;
  v[2 + nx * 2] = NaN;
  const quiver = windQuiver(u, v, { size: [nx, ny], spacing: [2, 2], mapWidth: 360 });
  // 360 pixels: 20 arrows across, every 5 cells, from cell 2
  assert.equal(quiver.stride, 5);
  assert.equal(quiver.arrows.length, 20 * 10 - 1);
  assert.deepEqual(quiver.arrows[0], { x: 7.5 * 2, y: 2.5 * 2, u: 3, v: -4, speed: 5 });
  // the fastest (5 m/s) spans 0.9 of the 10 m between arrows
  assert.ok(Math.abs(quiver.metresPerSpeed * 5 - 9) < 1e-9);
  assert.equal(quiver.reference, 5);
});

test('the reference speed is round and at most the fastest; still air has none', () => {
  assert.equal(referenceSpeed(5.86), 5);
  assert.equal(referenceSpeed(1.9), 1);
  assert.equal(referenceSpeed(0.37), 0.2);
  const still = windQuiver(new Float32Array(4), new Float32Array(4), {
    size: [2, 2],
    spacing: [1, 1],
    mapWidth: 36,
  });
  assert.equal(still.reference, 0);
});

test('an arrow is centred on its cell and points along the wind, its head at the front', () => {
  const path = arrowPath(10, 10, 4, -2, 1);
  const numbers = path.match(/-?[\d.]+/g).map(Number);
  // the shaft from (8, 11) to (12, 9), then two barbs from its tip
  assert.deepEqual(numbers.slice(0, 4), [8, 11, 12, 9]);
  assert.deepEqual(numbers.slice(4, 6), [12, 9]);
  const barb = Math.hypot(numbers[6] - 12, numbers[7] - 9);
  assert.ok(Math.abs(barb - 1) < 1e-3, 'the head as long as asked');
  assert.ok(numbers[6] < 12, 'barbs point back');
  assert.equal(arrowPath(0, 0, 0, 0), '');
});
