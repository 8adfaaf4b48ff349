// An immersed-boundary run for the --mask-buildings tests: a temperature dump whose cells inside
// the buildings (boxes in metres) hold the boundary's own number, never missing, and the
// converter masking them with the buildings as STL.
import fs from 'node:fs';
import path from 'node:path';
import { convertOk } from './runTool.js';
import { insideBoxes } from './boxCells.js';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';
import { readFrameCodes } from '../../tools/io/datasetReader.js';

/** The number an immersed boundary leaves inside its buildings, in K. */
export const INSIDE_VALUE = 250;

/**
 * Writes `folder`/run/T_0.txt, an EULAG dump on `grid` ({ dimensions, spacing }) holding
 * INSIDE_VALUE in the cells whose centres lie inside `boxes` ([x0, y0, z0, x1, y1, z1]) and
 * field(i, j, k) elsewhere. Returns the dump's glob for --var and `inside(i, j, k)`.
 */
export function writeImmersedRun(folder, grid, boxes, field) {
  const [nx, ny, nz] = grid.dimensions;
  const inside = insideBoxes(boxes, grid.spacing);
  const run = path.join(folder, 'run');
  fs.mkdirSync(run);
  const values = new Float32Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        values[i + nx * (j + ny * k)] = inside(i, j, k) ? INSIDE_VALUE : field(i, j, k);
  writeEulagDump(path.join(run, 'T_0.txt'), values, grid);
  return { glob: path.join(run, 'T_*.txt'), inside };
}

/**
 * Converts the run (its glob) into `out` with the STL file `stl` as --buildings and
 * --mask-buildings; returns the dataset and the codes of its one frame.
 */
export function convertMasked(out, glob, stl) {
  const dataset = convertOk(
    out,
    '--var',
    `temperature=${glob}`,
    '--buildings',
    stl,
    '--mask-buildings',
  );
  return { dataset, codes: readFrameCodes(out, dataset, 'temperature', 0) };
}

/** The cells ("i,j,k") whose code is missing (0) where they lie outside, or not where inside. */
export function wronglyMasked(codes, [nx, ny, nz], inside) {
  const wrong = [];
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        if ((codes[i + nx * (j + ny * k)] === 0) !== inside(i, j, k)) wrong.push(`${i},${j},${k}`);
  return wrong;
}
