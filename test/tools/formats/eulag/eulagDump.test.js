import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { readEulagDump } from '../../../../tools/formats/eulag/eulagDump.js';
import { temporaryFolder } from '../../../helpers/temporary.js';

const folder = temporaryFolder();
let counter = 0;
function dump(text) {
  const file = path.join(folder, `dump${counter++}.txt`);
  fs.writeFileSync(file, text);
  return file;
}

/** A 3×2×2 grid of 4 m cells, values v(i, j, k) = 300 + i + 10 j + 100 k. */
function lines({
  order = 'x',
  separator = ' ',
  format = (v) => String(v),
  coordinates = 'metres',
} = {}) {
  const out = [];
  const point = (i, j, k) => {
    const c = coordinates === 'metres' ? [2 + 4 * i, 2 + 4 * j, 2 + 4 * k] : [i + 1, j + 1, k + 1];
    out.push([...c, 300 + i + 10 * j + 100 * k].map(format).join(separator));
  };
  if (order === 'x')
    for (let k = 0; k < 2; k++)
      for (let j = 0; j < 2; j++) for (let i = 0; i < 3; i++) point(i, j, k);
  else
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 2; j++) for (let k = 0; k < 2; k++) point(i, j, k);
  return out;
}

function expectGrid(result) {
  assert.deepEqual(result.grid.dimensions, [3, 2, 2]);
  for (let k = 0; k < 2; k++) {
    for (let j = 0; j < 2; j++) {
      for (let i = 0; i < 3; i++)
        assert.equal(result.values[i + 3 * (j + 2 * k)], 300 + i + 10 * j + 100 * k);
    }
  }
}

test('infers a 4 m grid of cell centres, x fastest, and its origin', () => {
  const result = readEulagDump(dump(lines().join('\n') + '\n'));
  expectGrid(result);
  assert.deepEqual(result.grid.spacing, [4, 4, 4]);
  assert.deepEqual(result.grid.origin, [0, 0, 0]);
  assert.equal(result.grid.coordinates, 'metres');
  assert.equal(result.points, 12);
  assert.deepEqual([result.min, result.max], [300, 412]);
});

test('reads z-fastest order, tabs, commas, CRLF and a last line without newline', () => {
  expectGrid(readEulagDump(dump(lines({ order: 'z', separator: '\t' }).join('\r\n'))));
  expectGrid(readEulagDump(dump(lines({ separator: ', ' }).join('\n'))));
  const shuffled = lines().sort(() => 0.5 - Math.random());
  expectGrid(readEulagDump(dump(shuffled.join('\n'))));
});

test('reads Fortran exponents with E and D, signs and comments', () => {
  const fortran = (v) => {
    const exponent = Math.floor(Math.log10(Math.abs(v))) + 1;
    return `${v < 0 ? '-' : ''}0.${String(Math.round((Math.abs(v) / 10 ** exponent) * 1e7)).padStart(7, '0')}D+${String(exponent).padStart(2, '0')}`;
  };
  const text = [
    '# EULAG run, theta',
    '! written by Fortran',
    ...lines({ format: fortran, separator: '  ' }),
    '',
  ].join('\n');
  expectGrid(readEulagDump(dump(text)));
  expectGrid(
    readEulagDump(dump(lines({ format: (v) => v.toExponential(6).replace('e', 'E') }).join('\n'))),
  );
});

test('integer coordinates from 1 in steps of 1 are grid indices', () => {
  const result = readEulagDump(dump(lines({ coordinates: 'indices' }).join('\n')));
  expectGrid(result);
  assert.equal(result.grid.coordinates, 'indices');
  assert.equal(result.grid.spacing, null);
});

test('-1e34, NaN, values <= -1e30 and the given missing value are missing', () => {
  const text = lines().map((line, n) => {
    const parts = line.split(' ');
    if (n === 0) parts[3] = '-0.1000000E+35';
    if (n === 1) parts[3] = 'NaN';
    if (n === 2) parts[3] = '-9.9e29';
    if (n === 3) parts[3] = '-999';
    if (n === 4) parts[3] = '-2e30';
    return parts.join(' ');
  });
  const result = readEulagDump(dump(text.join('\n')), { missing: -999 });
  assert.equal(result.missing, 4);
  assert.ok(
    Number.isNaN(result.values[0]) &&
      Number.isNaN(result.values[1]) &&
      Number.isNaN(result.values[3]),
  );
  assert.equal(result.values[2], Math.fround(-9.9e29));
  assert.ok(Number.isNaN(result.values[4]));
});

test('a malformed line names the file and the line', () => {
  const text = lines();
  text[4] = '18.0 6.0 2.0 301.5x';
  const file = dump(text.join('\n'));
  assert.throws(
    () => readEulagDump(file),
    (error) =>
      error.name === 'InputError' &&
      error.message.startsWith(`${file}:5: expected 4 numbers`) &&
      error.message.includes('301.5x'),
  );
  const short = lines();
  short[2] = '10.0 2.0 2.0';
  assert.throws(() => readEulagDump(dump(short.join('\n'))), /:3: expected 4 numbers/);
  const long = lines();
  long[7] = `${long[7]} 5`;
  assert.throws(() => readEulagDump(dump(long.join('\n'))), /:8: expected 4 numbers/);
});

test('a point off the regular grid names its line', () => {
  const text = lines();
  text[6] = text[6].replace(/^2 /, '3.3 ');
  assert.throws(
    () => readEulagDump(dump(text.join('\n'))),
    /:7: x = 3\.3 is off the regular grid \(x from 2 in steps of 4\)/,
  );
});

test('duplicate points name both lines', () => {
  const text = lines();
  text.push(text[3]);
  assert.throws(
    () => readEulagDump(dump(text.join('\n'))),
    /:13: duplicate point x = 2, y = 6, z = 2 \(already on line 4\)/,
  );
});

test('an incomplete grid says how many points are missing', () => {
  const text = lines();
  text.splice(5, 2);
  assert.throws(
    () => readEulagDump(dump(text.join('\n'))),
    /the 3×2×2 grid is incomplete: 2 of 12 points are missing \(the first at x = 10, y = 6, z = 2\)/,
  );
});

test('an empty file and a file of only comments are refused', () => {
  assert.throws(() => readEulagDump(dump('')), /the file is empty/);
  assert.throws(() => readEulagDump(dump('# nothing\n\n')), /no data lines/);
  assert.throws(() => readEulagDump(path.join(folder, 'absent.txt')), /cannot open \(ENOENT\)/);
});

test('lines that cross the 4 MB read chunks parse like any other', () => {
  // about 9 MB of lines: several chunk boundaries fall inside lines
  const nx = 200,
    ny = 200,
    nz = 6;
  const out = [];
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        out.push(
          `   ${(2 + 4 * i).toFixed(6)}    ${(2 + 4 * j).toFixed(6)}    ${(2 + 4 * k).toFixed(6)}    ${(i * 0.001 + j + k * 1000).toFixed(6)}`,
        );
      }
  const result = readEulagDump(dump(out.join('\n')));
  assert.deepEqual(result.grid.dimensions, [nx, ny, nz]);
  for (let n = 0; n < result.values.length; n += 997) {
    const i = n % nx,
      j = Math.floor(n / nx) % ny,
      k = Math.floor(n / (nx * ny));
    assert.equal(result.values[n], Math.fround(Number((i * 0.001 + j + k * 1000).toFixed(6))));
  }
});
