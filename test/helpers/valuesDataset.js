// A small dataset with exact values (values.zarr), converted by the command line from EULAG
// dumps: 40 × 35 × 3 cells of 2 m (two chunks of 32 along x and y, the second ones cut by the
// grid's edge), two frames, a block of missing voxels (a building) at i 3..5, j 33..34, k < 2.
// The values have four decimals, as the dumps write them: each is that decimal as float32.
import fs from 'node:fs';
import path from 'node:path';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';
import { convertOk } from './runTool.js';

export const VALUES_GRID = { dimensions: [40, 35, 3], spacing: [2, 2, 2] };
export const FRAMES = 2;

/** Whether a voxel is inside the building (missing). */
export const missing = (i, j, k) => i >= 3 && i < 6 && j >= 33 && k < 2;

/** The value of a voxel in frame t as the converter reads it (float32 of its four decimals). */
export function valueAt(i, j, k, t) {
  if (missing(i, j, k)) return NaN;
  const value = 300 + 0.1234 * k + 0.0071 * i - 0.0033 * j + 0.5 * t + 0.0001 * ((i * j) % 7);
  return Math.fround(Number(value.toFixed(4)));
}

/** Writes the dumps into `folder` and converts them into `folder`/dataset with `options`. */
export function valuesDataset(folder, ...options) {
  const [nx, ny, nz] = VALUES_GRID.dimensions;
  fs.mkdirSync(folder, { recursive: true });
  for (let t = 0; t < FRAMES; t++) {
    const values = new Float32Array(nx * ny * nz);
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) values[i + nx * (j + ny * k)] = valueAt(i, j, k, t);
    writeEulagDump(path.join(folder, `T_${t}.txt`), values, VALUES_GRID);
  }
  const out = path.join(folder, 'dataset');
  const dataset = convertOk(out, '--var', `temperature=${folder}/T_*.txt`, ...options);
  return { out, dataset };
}
