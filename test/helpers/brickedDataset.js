// A dataset whose grid spans several bricks of its Zarr store along every axis (150 × 140 × 70
// cells, bricks of 64: 3 × 3 × 2 at level 0, then 2 × 2 × 1 and 1; two frames), converted by the converter
// with `--format zarr` and its buildings from the volume's missing voxels: a warm plume over a
// cool floor, one building across the bricks' faces at x = 64 and y = 64, and a thin tower of
// missing voxels on the face x = 64 (half in either brick). Copies: `png` (PNG frames and the
// store), `store` (the store alone, as a grid too large for an atlas), and the same two without
// buildings (`png-masked`, `store-masked`), where the missing voxels are masked, not hidden.
import fs from 'node:fs';
import path from 'node:path';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';
import { convertTemperatures, editedCopy, storeOnlyCopy } from './storeDataset.js';

export const BRICKED_GRID = { dimensions: [150, 140, 70], spacing: [2, 2, 2] };

function missing(i, j, k) {
  const building = i >= 54 && i < 76 && j >= 52 && j < 74 && k < 40;
  const tower = i >= 63 && i < 65 && j >= 100 && j < 104 && k < 66;
  return building || tower;
}

/** Writes the four datasets under `folder` and returns their folders by name. */
export function brickedDatasets(folder) {
  const [nx, ny, nz] = BRICKED_GRID.dimensions;
  fs.mkdirSync(folder, { recursive: true });
  // two frames, the plume moved 20 cells east in the second
  for (let t = 0; t < 2; t++) {
    const values = new Float32Array(nx * ny * nz);
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          const r = Math.hypot((i - 80 - 20 * t) / 30, (j - 80) / 25, (k - 20) / 18);
          const ripple = 0.5 * Math.sin(i / 9) * Math.cos(j / 7);
          const value = 300 + 6 * Math.exp(-r * r) + 0.02 * k + ripple;
          values[i + nx * (j + ny * k)] = missing(i, j, k) ? NaN : value;
        }
    writeEulagDump(path.join(folder, `T_${t}.txt`), values, BRICKED_GRID);
  }
  // (no values.zarr: the tools' readouts are to go through the store's chunks, which exact
  // values would route them around; voxelValues.test.js tests those)
  const png = convertTemperatures(folder, '--buildings', 'mask', '--no-values');
  const folders = { png };
  folders.store = storeOnlyCopy(png, path.join(folder, 'store'));
  folders['png-masked'] = withoutBuildings(png, path.join(folder, 'png-masked'));
  folders['store-masked'] = withoutBuildings(folders.store, path.join(folder, 'store-masked'));
  return folders;
}

function withoutBuildings(from, to) {
  return editedCopy(from, to, (dataset) => {
    delete dataset.buildings;
    delete dataset.buildingsCoverMissing;
  });
}
