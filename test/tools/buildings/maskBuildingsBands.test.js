// --mask-buildings on a frame larger than the band the mask is applied in (2^20 values): the
// cells inside the buildings are missing in every band, the others keep their codes' values.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { binaryStl, boxTriangles } from '../../helpers/stlWriter.js';
import { convertMasked, writeImmersedRun, wronglyMasked } from '../../helpers/immersedRun.js';

const folder = temporaryFolder();
const grid = { dimensions: [128, 96, 90], spacing: [2, 2, 2] };
const [nx, ny, nz] = grid.dimensions;
// boxes in metres, [x0, y0, z0, x1, y1, z1]: one low, one reaching the top levels (the last bands)
const BOXES = [
  [10, 10, 0, 60, 50, 30],
  [150, 100, 0, 200, 160, 170],
];

test('--mask-buildings on a frame of more than one band', () => {
  assert.ok(nx * ny * nz > 2 ** 20);
  const run = writeImmersedRun(folder, grid, BOXES, (i, j, k) => 300 + 0.1 * (i % 10) + 0.05 * k);
  const stl = path.join(folder, 'buildings.stl');
  fs.writeFileSync(stl, binaryStl(BOXES.flatMap(boxTriangles)));
  const { dataset, codes } = convertMasked(path.join(folder, 'masked'), run.glob, stl);
  const [low, high] = dataset.variables.temperature.range;
  // the 250 K inside the buildings is gone from the range, which is that of the rest
  assert.ok(
    Math.abs(low - 300) < 1e-4 && Math.abs(high - (300.9 + 0.05 * (nz - 1))) < 1e-3,
    `${low}:${high}`,
  );
  const wrong = wronglyMasked(codes, grid.dimensions, run.inside);
  assert.deepEqual(wrong.slice(0, 10), [], `${wrong.length} cells masked wrongly (the first ten)`);
});
