import test from 'node:test';
import assert from 'node:assert/strict';
import { formatValue, niceTicks } from '../../src/app/legend.js';
import { codeHistogram } from '../../src/frames/codeCounts.js';

test('ticks are round values inside the range', () => {
  assert.deepEqual(niceTicks(300.43, 306.4), [302, 304, 306]);
  assert.deepEqual(niceTicks(300.43, 306.4, 8), [301, 302, 303, 304, 305, 306]);
  assert.deepEqual(niceTicks(302, 306, 4), [302, 303, 304, 305, 306]);
  assert.deepEqual(niceTicks(0.013, 0.05, 4), [0.02, 0.03, 0.04, 0.05]);
  assert.deepEqual(niceTicks(5, 5), [5]);
});

test('values get the decimals their span needs', () => {
  assert.equal(formatValue(300.4321, 6), '300.43');
  assert.equal(formatValue(300.4321, 0.2), '300.432');
  assert.equal(formatValue(1234.5, 4000), '1235');
});

test('the histogram counts codes and leaves missing voxels out', () => {
  const rgba = new Uint8Array([
    ...[7, 7, 7, 255],
    ...[7, 7, 7, 255],
    ...[0, 0, 0, 255],
    ...[9, 9, 9, 0],
    ...[255, 255, 255, 255],
  ]);
  const counts = codeHistogram(rgba);
  assert.equal(counts[7], 2);
  assert.equal(counts[0], 0, 'code 0 is missing');
  assert.equal(counts[9], 0, 'alpha 0 is missing');
  assert.equal(counts[255], 1);
});
