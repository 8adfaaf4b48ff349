// A converted dataset's buildings: --buildings converted on the dataset's grid into
// buildings.x3d, the buildings of the dataset already in --out kept when the volume is
// re-converted on the same grid, and the buildings' keys in dataset.json.
import fs from 'node:fs';
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { readFrameCodes } from '../io/datasetReader.js';
import { BUILDINGS_FILE, convertBuildings } from '../buildings/convertBuildings.js';
import { writeDatasetJson } from './convertWrite.js';

/** Converts --buildings into the folder, on the dataset's grid (the mask reads its volume there). */
export async function buildingsOnGrid(grid, plan, output, hooks) {
  return convertBuildings(
    plan.buildingSource,
    {
      grid: grid?.dimensions ? grid : null,
      datasetFolder: plan.buildings === 'mask' ? output.path() : null,
      outputFile: output.path(BUILDINGS_FILE),
    },
    hooks,
  );
}

/** --buildings added to `dataset` (a buildings-only one takes the buildings' grid). */
export async function addBuildings(dataset, plan, output, hooks) {
  if (plan.buildings === 'mask' && dataset.grid?.dimensions && !dataset.atlas)
    throw new InputError(
      `--buildings mask: the blocks are made from the volume's PNG frames, and this grid (${dataset.grid.dimensions.join('×')}) is too large for them; give the buildings from a file`,
    );
  writeDatasetJson(dataset, output);
  const result = await buildingsOnGrid(dataset.grid, plan, output, hooks);
  if (!dataset.grid) dataset.grid = result.grid;
  finishBuildings(dataset, output, result);
}

/** The buildings' keys in dataset.json, once buildings.x3d is written. */
export function finishBuildings(dataset, output, { summary }) {
  dataset.buildings = BUILDINGS_FILE;
  // where the buildings are, in the grid frame, for framing the camera
  dataset.buildingsExtent = summary.extent;
  // buildings that hide every missing voxel (blocks made from the mask, or footprints whose
  // cells hold all of them): pages showing them may let the ray caster skip its per-sample
  // mask (VolumeData missing="occluded")
  if (hidesMissing(output.path(), dataset, summary.hidden)) dataset.buildingsCoverMissing = true;
  else delete dataset.buildingsCoverMissing;
}

/** Re-converting a volume on the same grid keeps the buildings that were there (`previous`). */
export function keepBuildings(previous, dataset, plan, output, log) {
  if (!previous?.buildings || !sameGrid(previous.grid, dataset.grid)) return;
  fs.copyFileSync(path.join(plan.out, previous.buildings), output.path(previous.buildings));
  dataset.buildings = previous.buildings;
  if (previous.buildingsExtent) dataset.buildingsExtent = previous.buildingsExtent;
  // (not buildingsCoverMissing: the new volume's missing voxels may lie elsewhere)
  log(`buildings: kept ${previous.buildings} of the existing dataset (same grid)`);
}

function sameGrid(a, b) {
  return (
    JSON.stringify([a?.dimensions, a?.spacing, a?.origin, a?.crs]) ===
    JSON.stringify([b?.dimensions, b?.spacing, b?.origin, b?.crs])
  );
}

/**
 * Whether every missing voxel of each scalar variable's first frame is one of the `hidden`
 * cells (buildings stand still; the frames of one simulation share their missing voxels).
 */
function hidesMissing(folder, dataset, hidden) {
  const scalars = Object.keys(dataset.variables ?? {}).filter(
    (variable) => dataset.variables[variable].kind === 'scalar',
  );
  if (!hidden || scalars.length === 0 || !dataset.atlas) return false;
  for (const name of scalars) {
    const codes = readFrameCodes(folder, dataset, name, 0);
    for (let n = 0; n < codes.length; n++) if (codes[n] === 0 && !hidden[n]) return false;
  }
  return true;
}
