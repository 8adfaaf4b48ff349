import test from 'node:test';
import assert from 'node:assert/strict';
import {
  benchTransferFunction,
  classifiedTable,
  codeToTableEntry,
  resampledTable,
  resamplingFactor,
} from '../../src/shared/transferFunctions.js';

const near = (actual, expected, tolerance, message) =>
  assert.ok(Math.abs(actual - expected) <= tolerance, `${message}: ${actual} vs ${expected}`);

test('classifiedTable premultiplies and corrects opacity for the step', () => {
  const table = new Uint8Array([255, 128, 0, 51, 255, 255, 255, 255, 10, 20, 30, 0]);
  const half = classifiedTable(table, { stepVoxels: 0.5 });
  const alpha = 1 - Math.sqrt(1 - 0.2);
  near(half[3], alpha, 1e-7, 'opacity of half a voxel');
  near(half[0], alpha, 1e-7, 'red premultiplied');
  near(half[1], (128 / 255) * alpha, 1e-7, 'green premultiplied');
  assert.equal(half[7], 1, 'an opaque entry stays opaque at any step');
  assert.deepEqual([...half.slice(8)], [0, 0, 0, 0], 'a transparent entry adds nothing');
  // two half steps composite to one whole voxel
  near(1 - (1 - half[3]) ** 2, 0.2, 1e-7, 'two half steps make one voxel');
});

test('classifiedTable applies opacity and light factors, clamping both', () => {
  const table = new Uint8Array([200, 100, 0, 128]);
  const [r, g, b, a] = classifiedTable(table, { opacityFactor: 4, lightFactor: 2 });
  assert.equal(a, 1, 'opacity clamps at 1');
  assert.equal(r, 1, 'light clamps each channel at 1');
  near(g, 200 / 255, 1e-7, 'green doubled');
  assert.equal(b, 0);
  const none = classifiedTable(table, { opacityFactor: 0 });
  assert.deepEqual([...none], [0, 0, 0, 0], 'opacity factor 0 makes the volume invisible');
});

test('resampledTable reads as linear filtering would, exact at the original entries', () => {
  const table = new Float32Array([0, 0, 0, 0, 1, 0.5, 0.25, 1, 1, 1, 1, 1]);
  const factor = resamplingFactor(3, 20);
  assert.equal(factor, 5, 'the largest odd factor within the limit');
  const resampled = resampledTable(table, factor);
  assert.equal(resampled.length, 3 * 5 * 4);
  for (let entry = 0; entry < 3; entry++)
    assert.deepEqual(
      [...resampled.slice(4 * (entry * 5 + 2), 4 * (entry * 5 + 3))],
      [...table.slice(4 * entry, 4 * entry + 4)],
      `entry ${entry} at the centre of its resampled run`,
    );
  // between entries 0 and 1: resampled entry 4 is at table coordinate 4.5 / 15, i.e. 0.4 of the way
  near(resampled[4 * 4 + 3], 0.4, 1e-6, 'interpolated between entries');
  assert.deepEqual([...resampled.slice(0, 4)], [0, 0, 0, 0], 'clamped below the first entry');
  assert.throws(() => resampledTable(table, 4), /odd/);
  assert.equal(resamplingFactor(4096, 2048), 1, 'a table larger than the limit is kept');
});

test('codeToTableEntry reads entry c for code c over the full window, stretches a narrow one', () => {
  const map = (v, { scale, offset, min, max }) => Math.min(max, Math.max(min, v * scale + offset));
  const full = codeToTableEntry(0, 255, 256);
  for (const code of [0, 1, 100, 254, 255])
    near(map(code / 255, full), code + 0.5, 1e-9, `code ${code}`);
  // the paper's example: the window [64, 128] spreads 64 codes over the table
  const narrow = codeToTableEntry(64, 128, 256);
  near(map(64 / 255, narrow), 0.5, 1e-9, 'window start at the first entry');
  near(map(96 / 255, narrow), 128, 1e-9, 'window middle at the table middle');
  near(map(128 / 255, narrow), 255.5, 1e-9, 'window end at the last entry');
  near(map(10 / 255, narrow), 0.5, 1e-9, 'below the window: the first entry');
  near(map(1, narrow), 255.5, 1e-9, 'above the window: the last entry');
  // a resampled table (factor 7): code c still falls in the run of entries made from entry c
  const fine = codeToTableEntry(0, 255, 256, 7);
  for (const code of [0, 37, 255])
    assert.equal(Math.floor(map(code / 255, fine)), code * 7 + 3, `code ${code}, resampled`);
});

test('benchTransferFunction matches the peer harness: transparent 0, ramp over the window', () => {
  const table = benchTransferFunction(150, 180, 0.05);
  assert.deepEqual([...table.slice(0, 4)], [0, 0, 0, 0]);
  assert.deepEqual([...table.slice(4 * 100, 4 * 101)], [0, 0, 255, 0], 'below: blue, clear');
  assert.deepEqual([...table.slice(4 * 200, 4 * 201)], [255, 0, 0, 13], 'above: red, 0.05');
  assert.equal(table[4 * 165 + 1], 255, 'green in the middle');
});

test('the visible codes of a table: its opaque entries, the clamped ends to 0 and 1', async () => {
  const { visibleCodeRange, codeToTableEntry } =
    await import('../../src/shared/transferFunctions.js');
  // 256 entries, window 0..255: entry e is code e; codes 100..150 visible
  const values = new Float32Array(256 * 4);
  for (let e = 100; e <= 150; e++) values[4 * e + 3] = 0.1;
  const [low, high] = visibleCodeRange(values, codeToTableEntry(0, 255, 256));
  assert.ok(low <= 100 / 255 && low > 95 / 255, `low ${low * 255}`);
  assert.ok(high >= 150 / 255 && high < 155 / 255, `high ${high * 255}`);
  values[4 * 255 + 3] = 0.1;
  assert.equal(visibleCodeRange(values, codeToTableEntry(0, 255, 256))[1], 1);
  assert.equal(visibleCodeRange(new Float32Array(16), codeToTableEntry(0, 255, 4)), null);
});
