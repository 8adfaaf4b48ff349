// The sections' own range and colours (src/shared/sectionRange.js, sectionColours.js): the 2nd to
// 98th percentile of the values shown (numpy's linear percentiles), symmetric about 0 and drawn
// diverging (white at 0) when it crosses 0, viridis otherwise; missing values left out.
import test from 'node:test';
import assert from 'node:assert/strict';
import { percentile, sectionRange } from '../../src/shared/sectionRange.js';
import { MISSING_COLOUR, sectionColours } from '../../src/shared/sectionColours.js';
import { viridis } from '../../src/shared/colorMap.js';

test("percentiles are numpy's (linear between the nearest values)", () => {
  const sorted = Float64Array.from({ length: 101 }, (_, n) => n);
  assert.equal(percentile(sorted, 2), 2);
  assert.equal(percentile(sorted, 98), 98);
  // np.percentile([1, 2, 3, 4], [2, 98]) → [1.06, 3.94]
  const four = Float64Array.from([1, 2, 3, 4]);
  assert.ok(Math.abs(percentile(four, 2) - 1.06) < 1e-12);
  assert.ok(Math.abs(percentile(four, 98) - 3.94) < 1e-12);
});

test('the range of both sections, robust to a few extreme cells, missing left out', () => {
  const horizontal = Float32Array.from({ length: 100 }, (_, n) => 300 + n / 10);
  horizontal[5] = NaN;
  // one hot cell of a wall
  horizontal[6] = 400;
  const vertical = Float32Array.from([305, NaN, 306]);
  const { range, diverging, count } = sectionRange([horizontal, vertical]);
  assert.equal(count, 101);
  assert.equal(diverging, false);
  assert.ok(range[0] > 300 && range[0] < 300.4, `${range}`);
  assert.ok(range[1] > 309 && range[1] < 310, `${range}: the hot cell does not stretch it`);
});

test('signed values: symmetric about 0 and diverging; constant and empty sections', () => {
  const signed = Float32Array.from({ length: 200 }, (_, n) => -1 + n / 100);
  const { range, diverging } = sectionRange([signed]);
  assert.equal(diverging, true);
  assert.equal(range[0], -range[1]);
  assert.ok(Math.abs(range[1] - 0.96) < 0.02, `${range}`);
  const constant = sectionRange([new Float32Array(10).fill(300)]);
  assert.ok(constant.range[0] < 300 && constant.range[1] > 300);
  assert.deepEqual(sectionRange([Float32Array.from([NaN])]).count, 0);
});

test('the colours: white-grey at 0 on the diverging map, viridis otherwise, one table', () => {
  const diverging = sectionColours({ range: [-2, 2], diverging: true });
  assert.equal(diverging.map, 'RdBu_r');
  assert.deepEqual(diverging.colour(0), [247, 247, 247, 255]);
  // blue below 0, red above
  const [low, high] = [diverging.colour(-2), diverging.colour(2)];
  assert.ok(low[2] > low[0] && high[0] > high[2], `${low} ${high}`);
  assert.deepEqual(Array.from(diverging.table.slice(4 * 128, 4 * 128 + 4)), [247, 247, 247, 255]);
  assert.deepEqual(diverging.colour(NaN), MISSING_COLOUR);
  const sequential = sectionColours({ range: [300, 310], diverging: false });
  assert.equal(sequential.map, 'viridis');
  assert.deepEqual(sequential.colour(305), [...viridis(0.5), 255]);
  assert.deepEqual(Array.from(sequential.table.slice(4, 8)), [...viridis(0), 255]);
});
