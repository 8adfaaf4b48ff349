// The level anomaly and the change from a frame of one spilled frame (derivedAnomaly.js,
// derivedChange.js), in bands smaller than a level and not aligned with the levels, as a huge grid
// is read: the same as the whole frame at once.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { writeAnomalyFrame } from '../../../tools/convert/derivedAnomaly.js';
import { writeChangeFrame } from '../../../tools/convert/derivedChange.js';

const folder = temporaryFolder();
const dimensions = [5, 3, 4];
const [nx, ny, nz] = dimensions;
const cells = nx * ny;

/** A raw frame: float32 in voxel order, NaN missing. */
function rawFrame(name, value) {
  const values = Float32Array.from({ length: cells * nz }, (_, n) =>
    value(n % cells, Math.floor(n / cells)),
  );
  const file = path.join(folder, `${name}.f32`);
  fs.writeFileSync(file, new Uint8Array(values.buffer));
  return file;
}

const read = (file) => new Float32Array(new Uint8Array(fs.readFileSync(file)).buffer);

test('a frame in bands of 4 voxels: each value less its level mean; a level all missing stays so', () => {
  // level 2 all missing, a missing cell in level 0
  const value = (n, k) =>
    k === 2 || (k === 0 && n === 7) ? NaN : 280 + 2 * k + Math.sin(n * 1.3 + k);
  const source = rawFrame('theta', value);
  for (const bandVoxels of [4, 7, 1000]) {
    const out = path.join(folder, `anomaly-${bandVoxels}.f32`);
    const summary = writeAnomalyFrame({ sourceFile: source, rawFile: out, dimensions }, bandVoxels);
    const anomaly = read(out);
    let [min, max] = [Infinity, -Infinity];
    for (let k = 0; k < nz; k++) {
      const valid = Array.from({ length: cells }, (_, n) => Math.fround(value(n, k))).filter(
        (v) => !Number.isNaN(v),
      );
      const mean = valid.reduce((sum, v) => sum + v, 0) / valid.length;
      for (let n = 0; n < cells; n++) {
        const expected = Math.fround(Math.fround(value(n, k)) - mean);
        const got = anomaly[n + cells * k];
        if (Number.isNaN(expected)) assert.ok(Number.isNaN(got), `band ${bandVoxels}: ${n}, ${k}`);
        else {
          assert.equal(got, expected, `band ${bandVoxels}: ${n}, ${k}`);
          [min, max] = [Math.min(min, got), Math.max(max, got)];
        }
      }
    }
    assert.deepEqual(summary, { min, max, missing: cells + 1 });
  }
});

test('the change from a reference frame, in bands: missing where either is', () => {
  const now = rawFrame('now', (n, k) => (n === 3 ? NaN : 10 + n + k));
  const then = rawFrame('then', (n, k) => (k === 1 && n === 4 ? NaN : 9 + n));
  const out = path.join(folder, 'change.f32');
  const summary = writeChangeFrame({ rawFiles: [now, then], rawFile: out }, 6);
  const change = read(out);
  for (let k = 0; k < nz; k++)
    for (let n = 0; n < cells; n++) {
      const got = change[n + cells * k];
      if (n === 3 || (k === 1 && n === 4)) assert.ok(Number.isNaN(got));
      else assert.equal(got, 1 + k);
    }
  assert.deepEqual(summary, { min: 1, max: nz, missing: nz + 1 });
});
