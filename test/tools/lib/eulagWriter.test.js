import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { writeE15, writeFixed, writeEulagDump } from '../../../tools/lib/eulagWriter.js';
import { readEulagDump } from '../../../tools/formats/eulag/eulagDump.js';
import { temporaryFolder } from '../../helpers/temporary.js';

const folder = temporaryFolder();
const format = (write, ...args) => {
  const buffer = Buffer.alloc(64);
  return buffer.toString('latin1', 0, write(buffer, 0, ...args));
};

test('E15.7 is Fortran list output, right-aligned in 15 columns', () => {
  assert.equal(format(writeE15, 301.2345678), '  0.3012346E+03');
  assert.equal(format(writeE15, -1e34), ' -0.1000000E+35');
  assert.equal(format(writeE15, 0), '  0.0000000E+00');
  assert.equal(format(writeE15, 0.00123), '  0.1230000E-02');
  assert.equal(format(writeE15, 9.99999999), '  0.1000000E+02');
});

test('fixed decimals round half away from zero and keep the sign', () => {
  assert.equal(format(writeFixed, 301.23456, 3), '301.235');
  assert.equal(format(writeFixed, -0.5, 1), '-0.5');
  assert.equal(format(writeFixed, -0.00001, 2), '0.00');
  assert.equal(format(writeFixed, 2, 1), '2.0');
});

test('a written dump reads back to the same grid and values, in both line orders', () => {
  const grid = { dimensions: [5, 4, 3], spacing: [4, 4, 2] };
  const values = Float32Array.from({ length: 60 }, (_, n) => (n === 7 ? NaN : 300 + n / 7));
  for (const [format, order] of [
    ['E15.7', 'x-fastest'],
    ['fixed', 'z-fastest'],
  ]) {
    const file = path.join(folder, `${format}.txt`);
    writeEulagDump(file, values, grid, { format, order, decimals: 5 });
    assert.equal(fs.existsSync(`${file}.partial`), false);
    const back = readEulagDump(file);
    assert.deepEqual(back.grid.dimensions, [5, 4, 3]);
    assert.deepEqual(back.grid.spacing, [4, 4, 2]);
    for (let n = 0; n < 60; n++) {
      if (n === 7) assert.ok(Number.isNaN(back.values[n]));
      else assert.ok(Math.abs(back.values[n] - values[n]) < 1e-4, `${format} ${n}`);
    }
  }
});
