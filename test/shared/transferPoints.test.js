import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import {
  parsePreset,
  pointCodes,
  presetJson,
  tableFromPoints,
} from '../../src/shared/transferPoints.js';
import { sharedData } from '../helpers/sharedData.js';

const grey = (n) => [n, n, n, n];
const ramp = Array.from({ length: 18 }, (_, n) => grey(n * 15));

test("points over the paper's windows: 16 codes each over [1, 254], 4 over [64, 128]", () => {
  const full = pointCodes([1, 254]);
  assert.equal(full.length, 18);
  assert.equal(full[0], 0);
  assert.equal(full[17], 255);
  assert.ok(Math.abs(full[2] - full[1] - 253 / 16) < 1e-12);
  const narrow = pointCodes([64, 128]);
  assert.equal(narrow[2] - narrow[1], 4, 'each slider covers 4 codes');
  assert.equal(narrow[1], 66);
  assert.equal(narrow[16], 126);
});

test('the table interpolates between points, holds the ends of the window, keeps 0 and 255', () => {
  const table = tableFromPoints(ramp, [64, 128]);
  const entry = (code) => [...table.slice(4 * code, 4 * code + 4)];
  assert.deepEqual(entry(0), grey(0), 'code 0: point 0');
  assert.deepEqual(entry(255), grey(255), 'code 255: point 17');
  assert.deepEqual(entry(10), grey(15), 'below the window: the first movable point');
  assert.deepEqual(entry(66), grey(15), 'at point 1');
  assert.deepEqual(
    entry(68),
    grey(23),
    'half way from point 1 (66) to point 2 (70): 22.5, rounded',
  );
  assert.deepEqual(entry(70), grey(30), 'at point 2');
  assert.deepEqual(entry(200), grey(240), 'above the window: the last movable point');
});

test("the paper's own 18-point preset loads", (t) => {
  const preset = sharedData('madrid-aqm/initTransferColors_aqm.json');
  if (preset.skip) return t.skip(preset.skip);
  const { points, window } = parsePreset(JSON.parse(fs.readFileSync(preset.file, 'utf8')));
  assert.equal(points.length, 18);
  assert.deepEqual(points[10], [241, 30, 0, 255]);
  assert.equal(window, null, 'the paper keeps its window in the page');
  const table = tableFromPoints(points);
  assert.equal(table[4 * 255 + 3], 255);
});

test('presets round-trip through Canyon’s format; bad presets name the field', () => {
  const saved = presetJson(ramp, [20, 200]);
  assert.deepEqual(parsePreset(JSON.parse(JSON.stringify(saved))), {
    points: ramp,
    window: [20, 200],
  });
  assert.throws(() => parsePreset({}, 'x.json'), /x\.json: not a transfer function preset/);
  assert.throws(
    () => parsePreset({ colors: { components: ramp.slice(1) } }, 'x.json'),
    /x\.json: colors\.components has 17 points; the editor has 18/,
  );
  const components = ramp.map(([R, G, B, A], id) => ({ id, R, G, B, A }));
  components[3].G = 'lots';
  assert.throws(
    () => parsePreset({ colors: { components } }, 'x.json'),
    /x\.json: colors\.components\[3\]\.G is "lots"; give a number 0\.\.255/,
  );
  assert.throws(
    () => parsePreset({ format: 'canyon-transfer-function', points: ramp, window: [9, 3] }, 'y'),
    /y: window is \[9,3\]; give \[low, high\] codes/,
  );
  assert.throws(() => tableFromPoints(ramp.slice(2)), /points: give 18 points/);
});
