// A dataset converted with its Zarr store (npm run convert -- --format zarr) from a generated
// EULAG dump of 130 × 40 × 12 cells (three levels of detail: 130, 65 and 33 across), a warm
// blob over a cool floor with one building block missing, and a copy of it whose variable has no
// PNG frames (its frames in the store alone), as a grid too large for an atlas would be.
import fs from 'node:fs';
import path from 'node:path';
import { convertOk } from './runTool.js';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';

export const STORE_GRID = { dimensions: [130, 40, 12], spacing: [2, 2, 2] };

/** Writes `folder`/png (PNG frames and the store) and `folder`/store (the store alone). */
export function storeDatasets(folder, frames = 2) {
  const [nx, ny, nz] = STORE_GRID.dimensions;
  fs.mkdirSync(folder, { recursive: true });
  for (let t = 0; t < frames; t++) {
    const values = new Float32Array(nx * ny * nz);
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          const building = i >= 60 && i < 70 && j >= 15 && j < 25 && k < 6;
          const r = Math.hypot((i - 40 - 10 * t) / 25, (j - 20) / 12, (k - 4) / 5);
          values[i + nx * (j + ny * k)] = building ? NaN : 300 + 6 * Math.exp(-r * r) + 0.05 * k;
        }
    writeEulagDump(path.join(folder, `T_${t}.txt`), values, STORE_GRID);
  }
  const png = convertTemperatures(folder);
  const store = storeOnlyCopy(png, path.join(folder, 'store'));
  return { png, store };
}

/**
 * Converts the dumps T_*.txt in `folder` (the temperature, 299 to 307 K) with their store into
 * `folder`/png, with more of the converter's options; returns that folder.
 */
export function convertTemperatures(folder, ...options) {
  const png = path.join(folder, 'png');
  const input = `temperature=${folder}/T_*.txt`;
  convertOk(png, '--var', input, '--format', 'zarr', '--range', 'temperature=299:307', ...options);
  return png;
}

/** A copy of a converted dataset (`from`) at `to` whose frames are in its store alone. */
export function storeOnlyCopy(from, to) {
  return editedCopy(from, to, (dataset) => {
    for (const variable of Object.values(dataset.variables)) delete variable.frames;
    delete dataset.atlas;
    fs.rmSync(path.join(to, 'temperature'), { recursive: true, force: true });
  });
}

/** A copy of a dataset folder with its dataset.json changed by `change(dataset)`. */
export function editedCopy(from, to, change) {
  fs.cpSync(from, to, { recursive: true });
  const file = path.join(to, 'dataset.json');
  const dataset = JSON.parse(fs.readFileSync(file, 'utf8'));
  change(dataset);
  fs.writeFileSync(file, JSON.stringify(dataset, null, 1));
  return to;
}
