// EULAG dumps that are not what they claim: an absurd lattice refused from the counts before any
// grid is allocated, a stray point named as such, a UTF-8 BOM accepted, binary input refused
// without echoing its bytes.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { readEulagDump } from '../../../../tools/formats/eulag/eulagDump.js';
import { temporaryFolder } from '../../../helpers/temporary.js';

const folder = temporaryFolder();
let counter = 0;
function dump(content) {
  const file = path.join(folder, `hostile${counter++}.txt`);
  fs.writeFileSync(file, content);
  return file;
}

/** A 3×2×2 grid of 4 m cells. */
function lines() {
  const out = [];
  for (let k = 0; k < 2; k++)
    for (let j = 0; j < 2; j++)
      for (let i = 0; i < 3; i++) out.push(`${2 + 4 * i} ${2 + 4 * j} ${2 + 4 * k} ${300 + i}`);
  return out;
}

test('points claiming a 1000³ lattice are refused from the counts, before allocating', () => {
  // the diagonal of a 1000³ lattice of grid indices: about 14 KB of text
  const out = [];
  for (let n = 0; n < 1000; n++) out.push(`${n} ${n} ${n} 1`);
  const file = dump(out.join('\n'));
  assert.ok(fs.statSync(file).size < 15000);
  const before = process.memoryUsage().arrayBuffers;
  assert.throws(
    () => readEulagDump(file),
    (error) =>
      error.name === 'InputError' &&
      error.message.startsWith(
        `${file}: the coordinates span a 1000×1000×1000 lattice (1000000000 cells) ` +
          'but the file holds 1000 points',
      ),
  );
  // nothing near a gigabyte was allocated on the way
  assert.ok(process.memoryUsage().arrayBuffers - before < 100e6);
});

test('a stray point far from the grid is named as a stray, not a duplicate', () => {
  const text = lines();
  // on the 4 m lattice, a million metres away: with index wrap-around it looked like a duplicate
  text.push(`${2 + 4 * 2 ** 32} 2 2 301`);
  assert.throws(
    () => readEulagDump(dump(text.join('\n'))),
    (error) =>
      error.name === 'InputError' &&
      /:13: x = 17179869186 lies far from the other x \(2 to 10\)/.test(error.message) &&
      !/duplicate/.test(error.message),
  );
  const near = lines();
  near.push('2 2 400002 301');
  assert.throws(
    () => readEulagDump(dump(near.join('\n'))),
    /:13: z = 400002 lies far from the other z \(2 to 6\); .*; fix or remove the line/,
  );
});

test('a UTF-8 byte order mark is accepted', () => {
  const result = readEulagDump(dump(`\ufeff${lines().join('\n')}\n`));
  assert.deepEqual(result.grid.dimensions, [3, 2, 2]);
  assert.equal(result.values[0], 300);
});

test('binary input is refused without echoing its control bytes', () => {
  const hdf5 = Buffer.concat([
    Buffer.from([0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 0, 8, 8, 0, 4]),
    Buffer.alloc(64, 0x01),
    Buffer.from('\n1 1 1 1\n'),
  ]);
  for (const content of [hdf5, Buffer.from('1 1 1 1\n2 1 1 \x1b[31mred\x07\n')]) {
    assert.throws(
      () => readEulagDump(dump(content)),
      (error) =>
        error.name === 'InputError' &&
        /binary data, not a text dump/.test(error.message) &&
        // eslint-disable-next-line no-control-regex -- no raw control byte may reach the terminal
        !/[\x00-\x08\x0b-\x1f\x7f]/.test(error.message),
    );
  }
});

test('a malformed text line is quoted with control characters escaped', () => {
  const text = lines();
  text[2] = '10 2 2 3\u00e9x';
  assert.throws(
    () => readEulagDump(dump(text.join('\n'))),
    /:3: expected 4 numbers .*found "10 2 2 3/,
  );
});
