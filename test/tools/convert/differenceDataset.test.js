// npm run difference: A − B of two datasets built here equals the difference of their values
// within a code of each (and of the difference's own coding), missing where either is missing;
// grids that differ are refused saying how.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { convertOk, runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { readDatasetJson, readFrameCodes } from '../../../tools/io/datasetReader.js';
import { decodeValue, quantisationError } from '../../../src/shared/valueEncoding.js';

const folder = temporaryFolder();
const grid = { dimensions: [6, 5, 4], spacing: [2, 2, 2] };
const count = 6 * 5 * 4;
// a building at voxels 0..3 in A only (B's scenario removed it: a "new building" in A)
const base = (n, t) => 300 + (n % 6) * 0.2 + (Math.floor(n / 30) % 4) * 0.5 + t;
const scenarioA = (n, t) => (n < 4 ? NaN : base(n, t) - 0.8 * ((n % 5) / 4));
const scenarioB = (n, t) => base(n, t);

function dataset(name, f, frames = 2, dimensions = grid.dimensions) {
  const run = path.join(folder, `${name}-run`);
  fs.mkdirSync(run);
  for (let t = 0; t < frames; t++)
    writeEulagDump(
      path.join(run, `T_${t}.txt`),
      new Float32Array(dimensions.reduce((p, q) => p * q)).map((_, n) => f(n, t)),
      { ...grid, dimensions },
    );
  const out = path.join(folder, name);
  convertOk(out, '--var', `temperature=${run}/T_*.txt`, '--units', 'temperature=K');
  return out;
}

test('A − B of two scenarios, frame by frame', () => {
  const a = dataset('a', scenarioA);
  const b = dataset('b', scenarioB);
  const out = path.join(folder, 'a-minus-b');
  const { code, stderr } = runTool('tools/difference.js', ['--quiet', '--out', out, a, b]);
  assert.equal(code, 0, stderr);
  const diff = readDatasetJson(out);
  const variable = diff.variables.temperature;
  assert.equal(variable.range[0], -variable.range[1]);
  assert.equal(variable.units, 'K');
  assert.deepEqual(diff.times, readDatasetJson(a).times);
  const [ra, rb] = [a, b].map((d) => readDatasetJson(d).variables.temperature.range);
  const tolerance =
    quantisationError(ra) + quantisationError(rb) + quantisationError(variable.range);
  for (let t = 0; t < 2; t++) {
    const codes = readFrameCodes(out, diff, 'temperature', t);
    for (let n = 0; n < count; n++) {
      if (n < 4) {
        assert.equal(codes[n], 0, `missing in A, missing in A − B (voxel ${n})`);
        continue;
      }
      const expected = scenarioA(n, t) - scenarioB(n, t);
      const actual = decodeValue(codes[n], variable.range);
      assert.ok(
        Math.abs(actual - expected) <= tolerance + 1e-6,
        `frame ${t} voxel ${n}: ${actual} vs ${expected}`,
      );
    }
  }
});

test('datasets on different grids or frames are refused, saying how', () => {
  const a = path.join(folder, 'a');
  const other = dataset('other-grid', scenarioB, 2, [6, 5, 3]);
  const grids = runTool('tools/difference.js', ['--out', path.join(folder, 'x'), a, other]);
  assert.equal(grids.code, 1);
  assert.match(
    grids.stderr,
    /^error: .*their grids differ in dimensions \(\[6,5,4\] against \[6,5,3\]\)/,
  );
  const short = dataset('one-frame', scenarioB, 1);
  const frames = runTool('tools/difference.js', ['--out', path.join(folder, 'y'), a, short]);
  assert.match(frames.stderr, /has 2 frame\(s\) but .* has 1; a difference needs the same frames/);
  assert.equal(fs.existsSync(path.join(folder, 'x')), false);
});
