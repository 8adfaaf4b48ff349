// A small run for the Zarr tests: temperature and a u, v, w wind over 70×66×5 cells (two bricks
// along x and y, so two levels of detail, odd sizes at the edges), two frames, with a block of
// missing cells (a building) and a few missing cells scattered about.
import fs from 'node:fs';
import path from 'node:path';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';

export const GRID = { dimensions: [70, 66, 5], spacing: [4, 4, 3] };

const missing = (i, j, k) =>
  (i >= 10 && i < 30 && j >= 20 && j < 41 && k < 3) || (i * 7 + j * 3 + k) % 29 === 0;

function field(f) {
  const [nx, ny, nz] = GRID.dimensions;
  const values = new Float32Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        values[i + nx * (j + ny * k)] = missing(i, j, k) ? NaN : f(i, j, k);
  return values;
}

/** Writes the run's dumps into `folder` and returns the converter's --var and --wind flags. */
export function writeZarrRun(folder) {
  fs.mkdirSync(folder, { recursive: true });
  for (let t = 0; t < 2; t++) {
    writeEulagDump(
      path.join(folder, `T_${t}.txt`),
      field((i, j, k) => 300 + 0.1 * i + 0.05 * j - 0.5 * k + t + Math.sin(i * j) * 0.3),
      GRID,
    );
    for (const [c, name] of ['u', 'v', 'w'].entries())
      writeEulagDump(
        path.join(folder, `${name}_${t}.txt`),
        field((i, j, k) => [Math.sin(i / 5 + t), Math.cos(j / 6), 0.1 * k - 0.2][c] * 3),
        GRID,
      );
  }
  return [
    ...['temperature=T', 'u=u', 'v=v', 'w=w'].flatMap((pair) => {
      const [name, prefix] = pair.split('=');
      return ['--var', `${name}=${path.join(folder, `${prefix}_*.txt`)}`];
    }),
    '--wind',
    'u,v,w',
    '--spacing',
    GRID.spacing.join(','),
    '--origin',
    '1000,2000,10',
  ];
}

/**
 * The reduction of levelReduction.js written plainly over a whole array, (t[, c], z, y, x)
 * codes: the reference the tests hold the converter's and Python's levels to.
 */
export function reduceReference({ shape, codes }, vector) {
  const [frames, ...rest] = shape;
  const channels = vector ? 3 : 1;
  const [nz, ny, nx] = vector ? rest.slice(1) : rest;
  const [mz, my, mx] = [nz, ny, nx].map((n) => Math.ceil(n / 2));
  const out = new Uint8Array(frames * channels * mz * my * mx);
  const at = (t, c, k, j, i) => (((t * channels + c) * nz + k) * ny + j) * nx + i;
  for (let t = 0; t < frames; t++)
    for (let k = 0; k < mz; k++)
      for (let j = 0; j < my; j++)
        for (let i = 0; i < mx; i++) {
          let inGrid = 0;
          let n = 0;
          const sums = [0, 0, 0];
          for (let kk = 2 * k; kk < Math.min(2 * k + 2, nz); kk++)
            for (let jj = 2 * j; jj < Math.min(2 * j + 2, ny); jj++)
              for (let ii = 2 * i; ii < Math.min(2 * i + 2, nx); ii++) {
                inGrid++;
                const values = Array.from(
                  { length: channels },
                  (_, c) => codes[at(t, c, kk, jj, ii)],
                );
                if (values.every((value) => value === 0)) continue;
                n++;
                values.forEach((value, c) => (sums[c] += value));
              }
          if (2 * n < inGrid) continue;
          for (let c = 0; c < channels; c++)
            out[(((t * channels + c) * mz + k) * my + j) * mx + i] = Math.floor(
              (2 * sums[c] + n) / (2 * n),
            );
        }
  return { shape: [frames, ...(vector ? [3] : []), mz, my, mx], codes: out };
}
