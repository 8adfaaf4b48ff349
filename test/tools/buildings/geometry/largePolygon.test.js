import test from 'node:test';
import assert from 'node:assert/strict';
import earcut from 'earcut';
import {
  simplifyLargeRings,
  triangulateFlat,
} from '../../../../tools/buildings/geometry/largePolygon.js';
import { seededRandom } from '../../../../src/shared/seededRandom.js';

const areaOf = (flat, a, b, c) =>
  ((flat[2 * b] - flat[2 * a]) * (flat[2 * c + 1] - flat[2 * a + 1]) -
    (flat[2 * b + 1] - flat[2 * a + 1]) * (flat[2 * c] - flat[2 * a])) /
  2;

/** A wobbly ring of n vertices around (x, y), counter-clockwise. */
function wobbly(n, x, y, radius, wobble, next) {
  const ring = [];
  for (let k = 0; k < n; k++) {
    const angle = (2 * Math.PI * k) / n;
    const r = radius + wobble * next();
    ring.push(x + r * Math.cos(angle), y + r * Math.sin(angle));
  }
  return ring;
}

function ringArea(flat, start, end) {
  let sum = 0;
  for (let n = start, m = end - 1; n < end; m = n++)
    sum += flat[2 * m] * flat[2 * n + 1] - flat[2 * n] * flat[2 * m + 1];
  return sum / 2;
}

test('large polygons with holes: every triangle inside, their areas add up to the polygon', () => {
  const next = seededRandom(3);
  const outer = wobbly(20000, 0, 0, 100, 0.5, next);
  // two holes, clockwise as a shapefile writes them
  const hole = (x) => {
    const ring = wobbly(3000, x, 0, 20, 0.2, next);
    const reversed = [];
    for (let n = ring.length - 2; n >= 0; n -= 2) reversed.push(ring[n], ring[n + 1]);
    return reversed;
  };
  const flat = [...outer, ...hole(-40), ...hole(40)];
  const holes = [20000, 23000];
  const triangles = triangulateFlat(flat, holes);
  assert.equal(triangles.length / 3, 26000 - 2 + 2 * 2);
  let total = 0;
  for (let n = 0; n < triangles.length; n += 3) {
    const area = areaOf(flat, triangles[n], triangles[n + 1], triangles[n + 2]);
    total += Math.abs(area);
  }
  const expected =
    ringArea(flat, 0, 20000) + ringArea(flat, 20000, 23000) + ringArea(flat, 23000, 26000);
  assert.ok(Math.abs(total - expected) < 1e-6 * expected, `${total} vs ${expected}`);
});

test('small polygons go to earcut unchanged', () => {
  const flat = [0, 0, 10, 0, 10, 10, 5, 5, 0, 10];
  assert.deepEqual(triangulateFlat(flat), earcut(flat));
});

// earcut alone fans out along a convex run: 10⁶ points on a circle would take hours
test('a convex ring of 200 000 vertices', { timeout: 30000 }, () => {
  const flat = wobbly(200000, 0, 0, 100, 0, () => 0);
  assert.equal(triangulateFlat(flat).length / 3, 199998);
});

test('large rings lose the vertices within the tolerance of their neighbours’ line', () => {
  const circle = [];
  for (let k = 0; k < 100000; k++) {
    const angle = (2 * Math.PI * k) / 100000;
    circle.push([100 * Math.cos(angle), 100 * Math.sin(angle)]);
  }
  const [kept] = simplifyLargeRings([circle], 0.005);
  // a chord of 2 sqrt(2 r tolerance) = 2 m keeps its middle within 5 mm of the arc
  assert.ok(kept.length > 300 && kept.length < 700, `${kept.length}`);
  // no dropped vertex lies farther than the tolerance from the chord that replaced it
  let worst = 0;
  let segment = 0;
  for (const point of circle) {
    const angle = (Math.atan2(point[1], point[0]) + 2 * Math.PI) % (2 * Math.PI);
    while (segment + 1 < kept.length) {
      const end = kept[segment + 1];
      if ((Math.atan2(end[1], end[0]) + 2 * Math.PI) % (2 * Math.PI) >= angle) break;
      segment++;
    }
    const [a, b] = [kept[segment], kept[(segment + 1) % kept.length]];
    const cross = (b[0] - a[0]) * (point[1] - a[1]) - (b[1] - a[1]) * (point[0] - a[0]);
    worst = Math.max(worst, Math.abs(cross) / Math.hypot(b[0] - a[0], b[1] - a[1]));
  }
  assert.ok(worst <= 0.005 + 1e-9, `${worst}`);
  // a square with a vertex every metre becomes its four corners; small rings stay as they are
  const square = [];
  for (let k = 0; k < 2000; k++) square.push([k, 0]);
  for (let k = 0; k < 2000; k++) square.push([2000, k]);
  for (let k = 2000; k > 0; k--) square.push([k, 2000]);
  for (let k = 2000; k > 0; k--) square.push([0, k]);
  assert.deepEqual(simplifyLargeRings([square], 0.005)[0], [
    [0, 0],
    [2000, 0],
    [2000, 2000],
    [0, 2000],
  ]);
  const small = square.slice(0, 1000);
  assert.equal(simplifyLargeRings([small], 0.005)[0], small);
});
