// fillMissing: the first layer of missing voxels takes its valid neighbours' mean; valid voxels
// and deeper missing ones are untouched.
import test from 'node:test';
import assert from 'node:assert/strict';
import { fillMissing } from '../../src/shared/missingFill.js';

test('missing voxels beside valid ones take their mean; deeper ones stay missing', () => {
  // 5 × 1 × 1: valid 100, 200, then three missing
  const filled = fillMissing(Uint8Array.from([100, 200, 0, 0, 0]), [5, 1, 1]);
  assert.deepEqual([...filled], [100, 200, 200, 0, 0]);
});

test('the mean is over all 26 neighbours that are valid, and rounds', () => {
  // 3 × 3 × 3, the centre missing, the rest 1 … 26 with one more missing
  const codes = Uint8Array.from({ length: 27 }, (_, n) => (n === 13 || n === 0 ? 0 : n));
  const filled = fillMissing(codes, [3, 3, 3]);
  const valid = [...codes].filter((code) => code !== 0);
  assert.equal(filled[13], Math.round(valid.reduce((a, b) => a + b, 0) / valid.length));
  // the corner's valid neighbours: 1, 3, 4, 9, 10, 12 (13 is missing)
  assert.equal(filled[0], Math.round((1 + 3 + 4 + 9 + 10 + 12) / 6));
  for (let n = 0; n < 27; n++) if (codes[n] !== 0) assert.equal(filled[n], codes[n]);
});
