import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { writeSpeedFrame } from '../../../tools/convert/derivedSpeed.js';

const folder = temporaryFolder();

test('writeSpeedFrame: the magnitude voxel by voxel across bands, NaN where a component is', () => {
  const count = 101;
  const components = [0, 1, 2].map((c) =>
    Float32Array.from({ length: count }, (_, n) =>
      (c === 1 && n === 40) || (c === 2 && n === 99) ? NaN : Math.sin(n * (c + 1)) * 4,
    ),
  );
  const rawFiles = components.map((values, c) => {
    const file = path.join(folder, `c${c}.f32`);
    fs.writeFileSync(file, new Uint8Array(values.buffer));
    return file;
  });
  const rawFile = path.join(folder, 'speed.f32');
  // bands of 7 voxels: the last one short
  const summary = writeSpeedFrame({ rawFiles, rawFile }, 7);
  const speed = new Float32Array(new Uint8Array(fs.readFileSync(rawFile)).buffer);
  assert.equal(speed.length, count);
  const expected = Float32Array.from({ length: count }, (_, n) =>
    Math.hypot(...components.map((values) => values[n])),
  );
  assert.deepEqual(speed, expected);
  assert.equal(summary.missing, 2);
  const present = [...expected].filter((value) => !Number.isNaN(value));
  assert.equal(summary.min, Math.min(...present));
  assert.equal(summary.max, Math.max(...present));
  // two components: w is taken as 0
  writeSpeedFrame({ rawFiles: rawFiles.slice(0, 2), rawFile }, 1000);
  const flat = new Float32Array(new Uint8Array(fs.readFileSync(rawFile)).buffer);
  assert.equal(flat[3], Math.fround(Math.hypot(components[0][3], components[1][3])));
});
