// What a conversion may claim before the converter reads, allocates or loops on its word: the
// grid a file's header declares (the dataset contract's limits), the disk space its spilled
// frames need, and the files an existing dataset.json names (a damaged one must not make the
// converter enumerate 10^53 bricks). Each check is arithmetic on the claim, never the work.
import fs from 'node:fs';
import { MAX_DIMENSION, MAX_VOXELS } from '../../src/shared/dataset/contract.js';
import { InputError } from '../support/InputError.js';
import { printablePath } from '../io/printable.js';

/** The most files a dataset.json may name (frames, store bricks, buildings, streamlines). */
export const MAX_DATASET_FILES = 2 ** 22;

/** Levels of detail past which every axis of any grid within the limits is one brick. */
const MAX_COUNTED_LEVELS = 64;

/**
 * Why a grid of `dimensions` ([nx, ny, nz] cells) is beyond the contract's limits, or null.
 * @param {number[]} dimensions
 * @param {string} [atLeast] 'at least ' where `dimensions` are the fewest cells there can be
 */
export function gridExcess(dimensions, atLeast = '') {
  const axis = dimensions.findIndex((n) => !(n <= MAX_DIMENSION));
  if (axis >= 0)
    return `${atLeast}${dimensions[axis]} cells along ${'xyz'[axis]}, more than the ${MAX_DIMENSION} a Canyon dataset holds on one axis`;
  const cells = dimensions.reduce((a, b) => a * b, 1);
  if (cells > MAX_VOXELS)
    return `${atLeast}${cells} cells, more than the ${MAX_VOXELS} (2^31) a Canyon dataset holds`;
  return null;
}

/**
 * Refuses a grid beyond the limits, as a source declares it, before any frame is read.
 * @param {string} where what declares it ("FILE: variable \"T\" (time 3, z 1000, …)")
 * @param {number[]} dimensions [nx, ny, nz] cells, or the fewest the declaration allows
 * @param {string} [declared] the grid as declared, when it is not `dimensions` cells
 */
export function checkDeclaredGrid(where, dimensions, declared = null) {
  const excess = gridExcess(dimensions, declared ? 'at least ' : '');
  if (excess)
    throw new InputError(
      `${where} declares a grid of ${declared ?? `${dimensions.join('×')} cells`} (x×y×z): ${excess}; crop or subsample it ` +
        'first (ncks -d x,0,999 IN OUT, or cdo selindexbox); no frame was read',
    );
}

/**
 * Refuses a conversion whose spilled float32 frames (`bytes`, kept until the end) cannot fit
 * on the disk of `folder`; `what` says what they are. Skipped where statfs is not answered.
 */
export function checkFreeSpace(folder, bytes, what, out) {
  let free;
  try {
    const stats = fs.statfsSync(folder);
    free = Number(stats.bavail) * Number(stats.bsize);
  } catch {
    return;
  }
  if (bytes <= free) return;
  const gb = (n) => `${(n / 1e9).toFixed(1)} GB`;
  throw new InputError(
    `--out ${printablePath(out)}: the conversion needs at least ${gb(bytes)} of disk for ${what} ` +
      `(float32, while converting), and ${printablePath(folder)} has ${gb(free)} free; free ` +
      'space, crop or subsample the input, or choose an --out on a larger disk; no frame was read',
  );
}

/**
 * How many files a parsed dataset.json names (as the contract's datasetFiles would list them),
 * counted without listing them; Infinity for a claim past any bound. For a store, its grid and
 * brick are three whole numbers ≥ 1 (checkDatasetClaims), so its loops run only over files.
 */
export function datasetFileCount(dataset) {
  let count = 1 + length(dataset?.streamlines) + (dataset?.buildings ? 1 : 0);
  if (dataset?.difference?.buildingsB) count++;
  const variables = Object.values(dataset?.variables ?? {});
  for (const variable of variables) count += length(variable?.frames);
  if (dataset?.store) count += storeFileCount(dataset, variables, length(dataset.times));
  if (dataset?.values) count += valuesFileCount(dataset, variables, length(dataset.times));
  return count;
}

/** The values store's zarr.json files and every chunk of its arrays (t × y × x chunks each). */
function valuesFileCount({ values, grid }, variables, frames) {
  const given = Array.isArray(grid?.dimensions) ? grid.dimensions : [];
  const chunks = [0, 1]
    .map((axis) => Math.ceil(Number(given[axis]) / values.chunk?.[2 - axis]))
    .reduce((product, n) => product * (n > 0 ? n : 0), 1);
  const arrays = variables.filter((variable) => variable?.values).length;
  const count = 1 + arrays * (1 + frames * chunks);
  // (NaN: a claim no bound can be put on)
  return Number.isNaN(count) ? Infinity : count;
}

/** The store's zarr.json files and every chunk its arrays may hold, counted level by level. */
function storeFileCount({ store, grid }, variables, frames) {
  const levels = Number(store.levels) > 1 ? Math.ceil(Number(store.levels)) : 1;
  if (levels > MAX_COUNTED_LEVELS) return Infinity;
  const given = Array.isArray(grid?.dimensions) ? grid.dimensions : [];
  let dimensions = [0, 1, 2].map((axis) => Number(given[axis]));
  let count = 1 + levels * 9;
  for (let level = 0; level < levels; level++) {
    const bricks = dimensions
      .map((n, axis) => Math.ceil(n / store.brick?.[2 - axis]))
      .reduce((product, n) => product * (n > 0 ? n : 0), 1);
    count += variables.length * (2 + frames * (1 + bricks));
    dimensions = dimensions.map((n) => Math.ceil(n / 2));
  }
  // (NaN: a claim no bound can be put on)
  return Number.isNaN(count) ? Infinity : count;
}

/**
 * Refuses a dataset.json whose claims no converter run should loop over: a grid beyond the
 * contract's limits, a store's grid or brick that are not whole numbers, or more than
 * MAX_DATASET_FILES files. `file` is where it was read.
 */
export function checkDatasetClaims(dataset, file) {
  const dimensions = dataset?.grid?.dimensions;
  const excess = Array.isArray(dimensions) ? gridExcess(dimensions.map(Number)) : null;
  const brick = dataset?.store?.brick;
  let claim = null;
  if (excess) claim = `a grid of ${printablePath(dimensions.join('×'))} cells: ${excess}`;
  else if (dataset?.store && !(wholeNumbers(dimensions) && wholeNumbers(brick)))
    claim = `a store whose grid.dimensions or store.brick are not three whole numbers ≥ 1`;
  else {
    const count = datasetFileCount(dataset);
    if (count > MAX_DATASET_FILES)
      claim =
        `${Number.isFinite(count) ? count : 'countless'} files (${length(dataset.times)} frame(s)` +
        `${dataset.store ? `, store bricks of ${brick.join('×')}` : ''}), more than the ` +
        `${MAX_DATASET_FILES} (2^22) a dataset may name`;
  }
  if (!claim) return;
  throw new InputError(
    `${printablePath(file)} claims ${claim}; it is damaged or was not written by Canyon: mend ` +
      'or remove it, or choose another folder (nothing was changed)',
  );
}

/** Whether a list starts with three whole numbers ≥ 1 (what the store's loops run over). */
function wholeNumbers(list) {
  return Array.isArray(list) && [0, 1, 2].every((n) => Number.isInteger(list[n]) && list[n] >= 1);
}

/** The length of a list as a loop over it would run, 0 for anything else. */
function length(list) {
  return typeof list?.length === 'number' && list.length > 0 ? list.length : 0;
}
