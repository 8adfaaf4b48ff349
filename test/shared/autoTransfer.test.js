import test from 'node:test';
import assert from 'node:assert/strict';
import { automaticFunction } from '../../src/shared/autoTransfer.js';
import { tableFromPoints } from '../../src/shared/transferPoints.js';

/** 256 code counts of `count(code)` voxels each. */
const counts = (count) => Float64Array.from({ length: 256 }, (_, code) => (code ? count(code) : 0));
/** The share of the voxels (by counts) whose code the table draws more than `alpha` opaque. */
function drawnShare(table, all, alpha = 8) {
  let drawn = 0;
  let total = 0;
  for (let code = 1; code < 256; code++) {
    total += all[code];
    if (table[4 * code + 3] > alpha) drawn += all[code];
  }
  return drawn / total;
}

test('an evenly spread field (wind speed) draws its tail, not a slab', () => {
  const all = counts(() => 100);
  const chosen = automaticFunction(
    { all, near: counts((c) => (c < 100 ? 100 : 1)) },
    {
      range: [0, 6],
    },
  );
  const table = tableFromPoints(chosen.points, chosen.window);
  // near the ground the air is slow: the low tail is drawn, a tenth of the voxels at most
  assert.ok(drawnShare(table, all) <= 0.1 && drawnShare(table, all) > 0.05);
  assert.ok(table[4 * 3 + 3] > 200, 'the slowest air is opaque');
  assert.equal(table[4 * 200 + 3], 0, 'the fast air aloft is clear');
  assert.ok(chosen.window[0] >= 1 && chosen.window[1] <= 30, chosen.window);
});

test('a warm street layer under cool air (the sample) draws the warm tail in warm colours', () => {
  // most of the box cool (codes 20..60), a tenth warm (60..200) where the buildings stand
  const all = counts((c) => (c >= 20 && c < 60 ? 1000 : c >= 60 && c <= 200 ? 30 : 0));
  const near = counts((c) => (c >= 40 && c <= 200 ? 100 : 0));
  const chosen = automaticFunction({ all, near }, { range: [300, 306] });
  const table = tableFromPoints(chosen.points, chosen.window);
  assert.equal(table[4 * 30 + 3], 0, 'the cool bulk is clear');
  assert.ok(table[4 * 150 + 3] > 200, 'the warm air is opaque');
  const [r, , b] = table.slice(4 * 150, 4 * 150 + 3);
  assert.ok(r > b + 100, 'in a warm colour');
  assert.equal(table[4 * 255 + 3], table[4 * 200 + 3], 'hot spots past the window stay drawn');
});

test('a signed field is diverging about 0, both tails drawn and 0 clear', () => {
  // u from -4 to 4 m/s: code 128 is 0
  const all = counts((c) => Math.exp(-(((c - 128) / 30) ** 2)) * 1000);
  const chosen = automaticFunction({ all, near: all }, { range: [-4, 4] });
  const table = tableFromPoints(chosen.points, chosen.window);
  const [low, high] = chosen.window;
  assert.ok(Math.abs((low + high) / 2 - 128) <= 0.5, `centred on 0's code: ${chosen.window}`);
  assert.ok(table[4 * 128 + 3] <= 1, '0 is clear');
  assert.ok(table[4 * 60 + 3] > 100 && table[4 * 196 + 3] > 100, 'both tails drawn');
  assert.ok(table[4 * 60 + 2] > table[4 * 60], 'negative blue');
  assert.ok(table[4 * 196] > table[4 * 196 + 2], 'positive red');
});

test('a frame with no value gives no function; a constant one a window of a few codes', () => {
  assert.equal(automaticFunction({ all: counts(() => 0), near: null }, { range: [0, 1] }), null);
  const chosen = automaticFunction(
    { all: counts((c) => (c === 40 ? 10 : 0)), near: null },
    { range: [0, 1] },
  );
  assert.ok(chosen.window[1] - chosen.window[0] >= 2);
  // at the codes' ends too: a valid window, its one value drawn
  for (const code of [1, 255]) {
    const end = automaticFunction(
      { all: counts((c) => (c === code ? 10 : 0)), near: null },
      { range: [0, 1] },
    );
    const [low, high] = end.window;
    assert.ok(low >= 1 && high <= 255 && high - low >= 2, `${end.window} for code ${code}`);
    assert.ok(tableFromPoints(end.points, end.window)[4 * code + 3] > 60, `code ${code} drawn`);
  }
});

test('a field of a few values has its extreme one drawn', () => {
  // five values, a fifth of the voxels each (the picker test's humidity)
  const all = counts((c) => ([10, 70, 130, 190, 250].includes(c) ? 100 : 0));
  const chosen = automaticFunction({ all, near: all }, { range: [5, 5.4] });
  const table = tableFromPoints(chosen.points, chosen.window);
  assert.ok(table[4 * 250 + 3] > 60, `the highest value drawn: ${table[4 * 250 + 3]}`);
  assert.equal(table[4 * 130 + 3], 0, 'the bulk clear');
});
