// A frame's codes where the viewer's tools look (the probe's ray, the plots' columns, the
// sections' layer and plane), as one function of a voxel, code(i, j, k). A frame of PNG atlases,
// or of a store small enough, is read whole (frameCodes.js, kept for the next tool); a larger
// store's frame is read chunk by chunk, only the chunks the tool's region crosses (a probe of a
// 2048² × 512 grid reads a few bricks, not its 2 GB), kept a while for the next look.
import { debugSwitch } from '../shared/debugSwitches.js';
import { frameCodes } from './frameCodes.js';
import {
  isZarrFrame,
  parseZarrFrame,
  zarrFrameChunk,
  zarrLevels,
} from '../shared/zarr/zarrFrames.js';

// a store's frame of at most this many voxels is read whole (one fetch of every chunk), unless
// the page's address has ?canyon-chunked-reads (for comparisons and tests)
const WHOLE_VOXELS = debugSwitch('canyon-chunked-reads') ? 0 : 2 ** 25;
// the chunks kept once read (a quarter of a gigabyte of 64³ codes)
const KEPT_CHUNKS = 1000;
const chunks = new Map();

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
  if (!isZarrFrame(url) || nx * ny * nz <= WHOLE_VOXELS) {
    const codes = await frameCodes(url, atlas);
    return { code: (i, j, k) => codes[i + nx * (j + ny * k)] };
  }
  const { store, variable } = parseZarrFrame(url);
  const [level] = await zarrLevels(store, variable);
  const shape = level.array.chunks.slice(-3).reverse();
  const wanted = regionChunks(region, dimensions, shape);
  const read = new Map();
  await Promise.all([...wanted.values()].map(async (b) => read.set(b.join(), await chunk(url, b))));
  const [cx, cy, cz] = shape;
  return {
    code(i, j, k) {
      const b = [Math.floor(i / cx), Math.floor(j / cy), Math.floor(k / cz)];
      const codes = read.get(b.join());
      if (!codes) throw new Error(`${url}: voxel ${i}, ${j}, ${k} is outside what was read`);
      return codes[i - b[0] * cx + cx * (j - b[1] * cy + cy * (k - b[2] * cz))];
    },
  };
}

function chunk(url, b) {
  const key = `${url}@${b.join()}`;
  let codes = chunks.get(key);
  if (codes) chunks.delete(key);
  else {
    codes = zarrFrameChunk(url, b).then((read) => read.codes);
    codes.catch(() => chunks.delete(key));
  }
  chunks.set(key, codes);
  while (chunks.size > KEPT_CHUNKS) chunks.delete(chunks.keys().next().value);
  return codes;
}

/** The chunks ([bx, by, bz], keyed) a region crosses. */
export function regionChunks(region, dimensions, shape) {
  const count = dimensions.map((n, axis) => Math.ceil(n / shape[axis]));
  const found = new Map();
  const add = (b) => found.set(b.join(), b);
  const all = (axis) => Array.from({ length: count[axis] }, (_, n) => n);
  const of = (cell, axis) => Math.floor(cell / shape[axis]);
  for (const part of region) {
    if (part.voxels) for (const voxel of part.voxels) add(voxel.map(of));
    if (part.column)
      for (const bz of all(2)) add([of(part.column[0], 0), of(part.column[1], 1), bz]);
    if (part.layer !== undefined)
      for (const by of all(1)) for (const bx of all(0)) add([bx, by, of(part.layer, 2)]);
    if (part.plane) {
      const [axis, cell] = part.plane;
      const other = 1 - axis;
      for (const bz of all(2))
        for (const bo of all(other)) {
          const b = [0, 0, bz];
          b[axis] = of(cell, axis);
          b[other] = bo;
          add(b);
        }
    }
  }
  return found;
}
