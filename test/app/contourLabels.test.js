// Where the isolines' values are printed (src/app/contourLabels.js), on d3-contour's lines of
// simple fields: each label on its line, along it as the map shows it (cells stretched or not),
// upright, every value labelled before any twice, none on the grid's border or a building's edge.
import test from 'node:test';
import assert from 'node:assert/strict';
import { contours } from 'd3-contour';
import { contourLabels } from '../../src/app/contourLabels.js';

const [nx, ny] = [120, 80];

/** d3-contour's lines of `field(i, j)` (image order) at `thresholds`, and its missing cells. */
function linesOf(field, thresholds) {
  const values = new Float64Array(nx * ny);
  for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) values[i + nx * j] = field(i, j);
  return {
    lines: contours().size([nx, ny]).thresholds(thresholds)(values),
    missing: (i, j) => Number.isNaN(values[i + nx * j]),
  };
}

test('labels lie on their lines, along them and upright', () => {
  // value = i: vertical lines, the line of t at x = t + 0.5 (cell centres at i + 0.5)
  const { lines, missing } = linesOf((i) => i, [20, 50, 80]);
  const labels = contourLabels(lines, { size: [nx, ny], missing, pixels: [3, 3] });
  assert.ok(labels.length >= 3, `${labels.length} labels`);
  assert.deepEqual([...new Set(labels.map((label) => label.value))].sort(), [20, 50, 80]);
  for (const { value, text, x, y, angle } of labels) {
    assert.equal(text, String(value));
    assert.ok(Math.abs(x - (value + 0.5)) < 1e-6, `label of ${value} at x ${x}`);
    assert.ok(y > 1 && y < ny - 1, 'not on the border');
    assert.equal(Math.abs(angle), 90);
  }
});

test('the angle is the line’s on the map as drawn: cells twice as wide as high', () => {
  // value = i + j: lines at 45° in cells, (2, −1) in pixels of 2 × 1 a cell
  const { lines, missing } = linesOf((i, j) => i + j, [100]);
  const labels = contourLabels(lines, { size: [nx, ny], missing, pixels: [2, 1], most: 3 });
  assert.ok(labels.length >= 1);
  for (const { x, y, angle } of labels) {
    assert.ok(Math.abs(x + y - 101) < 1e-6, `on the line: ${x} + ${y}`);
    assert.ok(Math.abs(angle - (Math.atan2(-1, 2) * 180) / Math.PI) < 1e-6, `${angle}°`);
  }
});

test('no label where a line runs along a building, few where told, apart from each other', () => {
  // a building over the middle: cells 50..69 × 20..59 missing
  const inside = (i, j) => i >= 50 && i < 70 && j >= 20 && j < 60;
  const { lines, missing } = linesOf((i, j) => (inside(i, j) ? NaN : i), [10, 30, 60, 100]);
  const labels = contourLabels(lines, { size: [nx, ny], missing, pixels: [4, 4], most: 6 });
  assert.ok(labels.length <= 6 && labels.length >= 4, `${labels.length} labels`);
  for (const { x, y } of labels) {
    const nearBuilding = x > 48 && x < 72 && y > 18 && y < 62;
    assert.ok(!nearBuilding, `a label at ${x}, ${y} by the building`);
  }
  for (const [n, a] of labels.entries())
    for (const b of labels.slice(n + 1))
      assert.ok(Math.hypot(4 * (a.x - b.x), 4 * (a.y - b.y)) > 20, 'labels apart');
  // a line too short for its label gets none
  assert.deepEqual(contourLabels(lines, { size: [nx, ny], missing, pixels: [0.1, 0.1] }), []);
});
