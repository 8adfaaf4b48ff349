// --mask-buildings on a frame larger than the band the mask is applied in (2^20 values): the
// cells inside the buildings are missing in every band, the others keep their codes' values.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { convertOk } from '../helpers/runTool.js';
import { temporaryFolder } from '../helpers/temporary.js';
import { writeEulagDump } from '../../tools/lib/eulagWriter.js';
import { readFrameCodes } from '../../tools/lib/datasetReader.js';
import { binaryStl, boxTriangles } from '../helpers/stlWriter.js';
import { insideBoxes } from '../helpers/boxCells.js';

const folder = temporaryFolder();
const grid = { dimensions: [128, 96, 90], spacing: [2, 2, 2] };
const [nx, ny, nz] = grid.dimensions;
// boxes in metres, [x0, y0, z0, x1, y1, z1]: one low, one reaching the top levels (the last bands)
const BOXES = [
  [10, 10, 0, 60, 50, 30],
  [150, 100, 0, 200, 160, 170],
];
const inside = insideBoxes(BOXES, grid.spacing);

test('--mask-buildings on a frame of more than one band', () => {
  assert.ok(nx * ny * nz > 2 ** 20);
  const run = path.join(folder, 'run');
  fs.mkdirSync(run);
  const values = new Float32Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        values[i + nx * (j + ny * k)] = inside(i, j, k) ? 250 : 300 + 0.1 * (i % 10) + 0.05 * k;
  writeEulagDump(path.join(run, 'T_0.txt'), values, grid);
  const stl = path.join(folder, 'buildings.stl');
  fs.writeFileSync(stl, binaryStl(BOXES.flatMap(boxTriangles)));
  const out = path.join(folder, 'masked');
  const dataset = convertOk(
    out,
    '--var',
    `temperature=${run}/T_*.txt`,
    '--buildings',
    stl,
    '--mask-buildings',
  );
  const [low, high] = dataset.variables.temperature.range;
  // the 250 K inside the buildings is gone from the range, which is that of the rest
  assert.ok(
    Math.abs(low - 300) < 1e-4 && Math.abs(high - (300.9 + 0.05 * (nz - 1))) < 1e-3,
    `${low}:${high}`,
  );
  const codes = readFrameCodes(out, dataset, 'temperature', 0);
  let wrong = 0;
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        if ((codes[i + nx * (j + ny * k)] === 0) !== inside(i, j, k)) wrong++;
  assert.equal(wrong, 0);
});
