// Frames of a Zarr store (STORE.zarr#VARIABLE/T, src/shared/zarr/zarrFrames.js): nothing fetched
// ahead (the renderer streams their bricks), their codes read at the grid's level, a histogram
// on a coarse level (the distribution's shape, quickly), and a tool's region read chunk by chunk
// where the frame is too large to read whole (a probe of a 2048² × 512 grid reads a few bricks).
import {
  isZarrFrame,
  parseZarrFrame,
  zarrFrameChunk,
  zarrFrameVolume,
  zarrLevels,
} from '../shared/zarr/zarrFrames.js';
import { codeCounts } from './codeCounts.js';

const HISTOGRAM_LEVEL = 2;
// the chunks kept once read (a quarter of a gigabyte of 64³ codes)
const KEPT_CHUNKS = 1000;
const chunks = new Map();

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

/** The chunks ([bx, by, bz], keyed) a tool's region crosses (see frameVolume.js). */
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

/** { code(i, j, k) } of the chunks a tool's region crosses. */
async function region(url, dimensions, wanted) {
  const { store, variable } = parseZarrFrame(url);
  const [level] = await zarrLevels(store, variable);
  const shape = level.array.chunks.slice(-3).reverse();
  const read = new Map();
  const crossed = [...regionChunks(wanted, dimensions, shape).values()];
  await Promise.all(crossed.map(async (b) => read.set(b.join(), await chunk(url, b))));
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

export const storeFrames = {
  kind: 'store',
  accepts: isZarrFrame,
  arrive: async () => true,
  codes: async (url) => (await zarrFrameVolume(url, 0)).codes,
  histogram: async (url) => codeCounts((await zarrFrameVolume(url, HISTOGRAM_LEVEL)).codes),
  overview: (url) => zarrFrameVolume(url, HISTOGRAM_LEVEL),
  region,
};
