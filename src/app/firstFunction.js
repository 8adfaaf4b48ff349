// The counts a variable's first function is chosen from (src/shared/autoTransfer.js): the codes
// of the frame the address opens on, all of them and those of the levels near the ground, where
// the buildings stand (the levels holding missing voxels, at most a quarter of the grid) or,
// without buildings, its lowest tenth. A frame of one value (an anomaly's first frame, where the
// run starts uniform) tells nothing: then the last frame's.
import { automaticFunction } from '../shared/autoTransfer.js';
import { frameSource } from '../frames/index.js';
import { frameCodes } from './frameCodes.js';

// a frame of at most this many voxels is counted whole (as frameVolume.js reads it whole), so a
// store's small frame gets the function its PNG atlas would
const OVERVIEW_VOXELS = 2 ** 25;

/**
 * @param {object} dataset dataset.json, validated
 * @param {object} variable its description (dataset.variables[name])
 * @param {string[]} urls its frames
 * @param {{ frame?: number, palette?: number[][] }} [options] the frame the view opens on (0),
 *   and automaticFunction's options (a palette of its own)
 * @returns {Promise<{ points: number[][], window: number[] } | null>}
 */
export async function firstFunction(dataset, variable, urls, { frame = 0, ...options } = {}) {
  const index = Math.min(urls.length - 1, Math.max(0, Math.floor(frame)));
  let counts = await frameCounts(dataset, urls[index]);
  if (distinctCodes(counts.all) < 3 && index !== urls.length - 1)
    counts = await frameCounts(dataset, urls.at(-1));
  return automaticFunction(counts, variable, options);
}

/** How many codes (missing left out) occur in counts. */
function distinctCodes(counts) {
  let distinct = 0;
  for (let code = 1; code < 256; code++) distinct += counts[code] > 0;
  return distinct;
}

/**
 * A frame's code counts, all and near the ground: of its codes, or, for a frame of more than
 * OVERVIEW_VOXELS whose source has an overview, of that (a store's coarse level: a 2048² × 512
 * frame is not read whole for this).
 */
async function frameCounts(dataset, url) {
  const source = frameSource(url);
  const voxels = dataset.grid.dimensions.reduce((a, b) => a * b, 1);
  const { codes, dimensions } =
    source.overview && voxels > OVERVIEW_VOXELS
      ? await source.overview(url)
      : { codes: await frameCodes(url, dataset.atlas), dimensions: dataset.grid.dimensions };
  const [nx, ny, nz] = dimensions;
  const all = new Float64Array(256);
  const byLevel = [];
  for (let k = 0; k < nz; k++) {
    const counts = new Float64Array(256);
    for (let n = nx * ny * k; n < nx * ny * (k + 1); n++) counts[codes[n]]++;
    byLevel.push(counts);
    for (let code = 1; code < 256; code++) all[code] += counts[code];
  }
  const near = new Float64Array(256);
  for (const k of nearGroundLevels(byLevel, nx * ny))
    for (let code = 1; code < 256; code++) near[code] += byLevel[k][code];
  return { all, near };
}

/**
 * The levels near the ground: from the lowest with air (under terrain a level is all missing),
 * those with buildings (some voxels missing), at most a quarter of the grid; without buildings
 * the lowest tenth.
 */
function nearGroundLevels(byLevel, cells) {
  const nz = byLevel.length;
  let ground = 0;
  while (ground < nz - 1 && byLevel[ground][0] >= cells) ground++;
  const levels = [];
  for (let k = ground; k < nz && levels.length < Math.ceil(nz / 4) && byLevel[k][0] > 0; k++)
    levels.push(k);
  if (levels.length > 0) return levels;
  return Array.from({ length: Math.min(nz - ground, Math.ceil(nz / 10)) }, (_, n) => ground + n);
}
