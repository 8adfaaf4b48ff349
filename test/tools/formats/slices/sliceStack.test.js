import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { readSliceStack } from '../../../../tools/formats/slices/sliceStack.js';
import { writePng } from '../../../../tools/io/pngFile.js';
import { temporaryFolder } from '../../../helpers/temporary.js';

const folder = temporaryFolder();

function slice(name, width, height, grey) {
  const rgba = new Uint8Array(width * height * 4);
  for (let n = 0; n < width * height; n++) {
    const g = grey(n % width, Math.floor(n / width));
    rgba.set(g === null ? [0, 0, 0, 0] : [g, g, g, 255], 4 * n);
  }
  const file = path.join(folder, name);
  writePng(file, rgba, width, height, 4);
  return file;
}

test('grey g stands for LO + g (HI - LO) / 255, alpha 0 is missing, row r is voxel row j', () => {
  const files = [0, 1, 2].map((k) =>
    slice(`s${k}.png`, 4, 3, (i, j) => (i === 3 && j === 2 ? null : 10 * i + 30 * j + 80 * k)),
  );
  const { values, grid, missing, min, max } = readSliceStack(files, [298, 313]);
  assert.deepEqual(grid.dimensions, [4, 3, 3]);
  assert.equal(missing, 3);
  for (let k = 0; k < 3; k++)
    for (let j = 0; j < 3; j++)
      for (let i = 0; i < 4; i++) {
        const value = values[i + 4 * (j + 3 * k)];
        if (i === 3 && j === 2) assert.ok(Number.isNaN(value));
        else assert.equal(value, Math.fround(298 + ((10 * i + 30 * j + 80 * k) * 15) / 255));
      }
  assert.equal(min, 298);
  // the largest grey present is 240 at (2, 2, 2); (3, 2, 2) is missing
  assert.equal(max, Math.fround(298 + (240 * 15) / 255));
});

test('slices of different sizes are refused, naming both', () => {
  const a = slice('a.png', 4, 3, () => 1);
  const b = slice('b.png', 4, 4, () => 1);
  assert.throws(
    () => readSliceStack([a, b], [0, 1]),
    new RegExp(`${b}: slice is 4×4 but the first slice \\(${a}\\) is 4×3`),
  );
});

test('an unreadable PNG is named', () => {
  const bad = path.join(folder, 'bad.png');
  fs.writeFileSync(bad, 'not a png');
  assert.throws(() => readSliceStack([bad], [0, 1]), new RegExp(`${bad}: unreadable PNG`));
});
