// An ENVI-met output folder for tests: the real EDX header of an ENVI-met v4 run
// (../shared/data/envimet) with an EDT body written from it (the body itself is not public):
// every variable a smooth field, distinct per variable, and a building of -999 near (20, 30).
import fs from 'node:fs';
import path from 'node:path';
import { sharedData } from './sharedData.js';

export const ENVIMET_HEADER = sharedData(
  'envimet/NewSimulationGebaeude1_AT_08.00.01 23.06.2015.EDX',
);
export const ENVIMET_GRID = { nx: 100, ny: 100, nz: 30, variables: 36 };

/** Variable v at cell (i, j, k). */
export function envimetValue(v, i, j, k) {
  return i >= 18 && i < 24 && j >= 28 && j < 34 && k < 6
    ? -999
    : 20 + v + 0.01 * i - 0.02 * j + 0.1 * k;
}

/** Writes the EDX (copied) and its EDT into `folder`; returns the EDX path. */
export function writeEnvimetRun(folder, { truncate = 0 } = {}) {
  const { nx, ny, nz, variables } = ENVIMET_GRID;
  fs.mkdirSync(folder, { recursive: true });
  const edx = path.join(folder, path.basename(ENVIMET_HEADER.file));
  fs.copyFileSync(ENVIMET_HEADER.file, edx);
  const body = new Float32Array(variables * nx * ny * nz);
  let n = 0;
  for (let v = 0; v < variables; v++)
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) body[n++] = envimetValue(v, i, j, k);
  const bytes = Buffer.from(body.buffer);
  fs.writeFileSync(edx.replace(/\.EDX$/, '.EDT'), bytes.subarray(0, bytes.length - truncate));
  return edx;
}
