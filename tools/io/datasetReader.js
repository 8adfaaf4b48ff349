// Reads a dataset folder back: dataset.json and the voxel codes of a frame, decoded from its atlas
// PNG with the contract's layout. Used by tools that work on existing datasets, tests and benches.
import fs from 'node:fs';
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { checkDatasetClaims } from '../convert/conversionLimits.js';
import { printablePath } from './printable.js';
import { readPng } from './pngFile.js';
import { unpackAtlas } from '../../src/shared/atlasLayout.js';
import { DATASET_FILE, validateDataset } from '../../src/shared/dataset/contract.js';

/**
 * A folder's dataset.json, parsed and checked against the contract and against claims no tool
 * should loop over (conversionLimits.js; throws InputError).
 */
export function readDatasetJson(folder) {
  const file = path.join(folder, DATASET_FILE);
  let text;
  try {
    text = fs.readFileSync(file, 'utf8');
  } catch (error) {
    throw new InputError(
      `${printablePath(file)}: cannot open (${error.code}); is ${printablePath(folder)} a dataset folder?`,
    );
  }
  let dataset;
  try {
    dataset = JSON.parse(text);
  } catch (error) {
    throw new InputError(`${printablePath(file)}: not valid JSON (${error.message})`);
  }
  try {
    validateDataset(dataset, file);
  } catch (error) {
    if (error.name !== 'DatasetError') throw error;
    throw new InputError(`${error.message}; convert the dataset again, or mend that key`);
  }
  checkDatasetClaims(dataset, file);
  return dataset;
}

/** Codes of frame t of a variable, in voxel order (3 interleaved channels for vectors). */
export function readFrameCodes(folder, dataset, variable, t) {
  const description = dataset.variables[variable];
  if (!description)
    throw new InputError(
      `${printablePath(folder)}: no variable "${variable}" (${Object.keys(dataset.variables).join(', ')})`,
    );
  const file = path.join(folder, description.frames[t]);
  const png = readPng(file);
  const { atlas } = dataset;
  if (png.width !== atlas.width || png.height !== atlas.height) {
    throw new InputError(
      `${printablePath(file)}: ${png.width}×${png.height}, but dataset.json says ${atlas.width}×${atlas.height}`,
    );
  }
  return unpackAtlas(png.rgba, atlas, 4, description.kind === 'vector' ? 3 : 1);
}
