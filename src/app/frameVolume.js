// A frame's codes where the viewer's tools look (the probe's ray, the plots' columns, the
// sections' layer and plane), as one function of a voxel, code(i, j, k). A frame of PNG atlases,
// or of a store small enough, is read whole (frameCodes.js, kept for the next tool); a larger
// frame whose source reads regions (a store's: chunk by chunk, src/frames/storeFrames.js) reads
// only what the tool's region crosses (a probe of a 2048² × 512 grid reads a few bricks, not its
// 2 GB).
import { debugSwitch } from '../shared/debugSwitches.js';
import { frameCodes } from './frameCodes.js';
import { frameSource } from '../frames/index.js';

// a store's frame of at most this many voxels is read whole (one fetch of every chunk), unless
// the page's address has ?canyon-chunked-reads (for comparisons and tests)
const WHOLE_VOXELS = debugSwitch('canyon-chunked-reads') ? 0 : 2 ** 25;

/**
 * @param {string} url the frame (an atlas, or STORE.zarr#VARIABLE/T)
 * @param {object} atlas the dataset's atlas layout (for atlas frames)
 * @param {number[]} dimensions the grid's [nx, ny, nz]
 * @param {object[]} region what the tool reads, any of: { voxels: [[i, j, k], …] },
 *   { column: [i, j] }, { layer: k }, { plane: [axis, cell] } (a vertical section across x, 0,
 *   or y, 1, at that cell)
 * @returns {Promise<{ code(i: number, j: number, k: number): number }>}
 */
export async function frameVolume(url, atlas, dimensions, region) {
  const [nx, ny, nz] = dimensions;
  const source = frameSource(url);
  if (!source.region || nx * ny * nz <= WHOLE_VOXELS) {
    const codes = await frameCodes(url, atlas);
    return { code: (i, j, k) => codes[i + nx * (j + ny * k)] };
  }
  return source.region(url, dimensions, region);
}
