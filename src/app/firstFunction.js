// The counts a variable's first function is chosen from (src/shared/autoTransfer.js): the codes
// of the frame the address opens on, all of them and those of the levels near the ground, where
// the buildings stand (the levels holding missing voxels, at most a quarter of the grid) or,
// without buildings, its lowest tenth. A frame of one value (an anomaly's first frame, where the
// run starts uniform) tells nothing: then the last frame's.
import { automaticFunction } from '../shared/autoTransfer.js';
import { frameVolume } from './frameVolume.js';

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

/** A frame's code counts, all and near the ground. */
async function frameCounts(dataset, url) {
  const [nx, ny, nz] = dataset.grid.dimensions;
  const layers = Array.from({ length: nz }, (_, k) => ({ layer: k }));
  const frame = await frameVolume(url, dataset.atlas, dataset.grid.dimensions, layers);
  const all = new Float64Array(256);
  const byLevel = [];
  for (let k = 0; k < nz; k++) {
    const counts = new Float64Array(256);
    for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) counts[frame.code(i, j, k)]++;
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
