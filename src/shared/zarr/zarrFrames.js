// A frame of a variable in a dataset's Zarr store (src/shared/dataset/README.md, "store"), named
// by one URL so that the frames of a store go wherever PNG atlas URLs go (VolumeData.setFrames,
// the viewer's tools): `<store>.zarr#<variable>/<frame index>`. Its levels of detail are the
// store's OME-Zarr multiscales for that variable, finest first (level 0 the grid, each next
// half). Opened arrays are kept per store, so each zarr.json is read once.
import { openZarrArray } from './zarrArray.js';
import { encodeValue } from '../valueEncoding.js';

const FRAME = /^(.*\.zarr)\/?#([A-Za-z_][\w-]*)\/(\d+)$/;
const stores = new Map();
// the ranges over which a foreign store's values become codes (src/shared/zarr/storeDataset.js)
const ranges = new Map();

/** The range over which the values of a store's variable (not codes already) become codes. */
export function setStoreRange(store, variable, range) {
  ranges.set(`${store}#${variable}`, range);
}

/** Whether a URL names a frame of a Zarr store. */
export function isZarrFrame(url) {
  return FRAME.test(url);
}

/** The frame URL of a variable's frame `t` in the store at `store` (a URL or a relative path). */
export function zarrFrameUrl(store, variable, t) {
  return `${store.replace(/\/+$/, '')}#${variable}/${t}`;
}

/** { store, variable, time } of a frame URL. */
export function parseZarrFrame(url) {
  const match = FRAME.exec(url);
  if (!match) throw new Error(`${url} is not a frame of a Zarr store (STORE.zarr#VARIABLE/FRAME)`);
  return { store: match[1], variable: match[2], time: Number(match[3]) };
}

/** The variable's levels of detail: [{ path, array, dimensions: [nx, ny, nz] }], finest first. */
export function zarrLevels(store, variable) {
  if (!stores.has(store)) stores.set(store, { root: readRoot(store), levels: new Map() });
  const kept = stores.get(store);
  if (!kept.levels.has(variable)) {
    const levels = kept.root.then(async (root) => {
      const scales = root.attributes?.ome?.multiscales ?? root.attributes?.multiscales ?? [];
      const scale = scales.find((entry) => entry.name === variable) ?? null;
      // a store without levels (written by others): the variable's array alone
      const paths = scale ? scale.datasets.map(({ path }) => path) : [variable];
      return Promise.all(
        paths.map(async (path) => {
          const array = await openZarrArray(`${store}/${path}`);
          const [nz, ny, nx] = array.shape.slice(-3);
          return { path, array, dimensions: [nx, ny, nz] };
        }),
      );
    });
    levels.catch(() => kept.levels.delete(variable));
    kept.levels.set(variable, levels);
  }
  return kept.levels.get(variable);
}

/** The codes of a frame at a level (i + nx (j + ny k)) and that level's dimensions. */
export async function zarrFrameVolume(url, level = 0) {
  const { store, variable, time } = parseZarrFrame(url);
  const levels = await zarrLevels(store, variable);
  const chosen = levels[Math.min(level, levels.length - 1)];
  const leading = frameIndices(store, chosen, time);
  const values = await chosen.array.volume(leading);
  return { codes: codesOf(values, store, variable, chosen), dimensions: chosen.dimensions };
}

/**
 * One chunk of a frame at the grid's level (level 0), as codes: { codes (the chunk's whole
 * shape, x fastest), shape: [cx, cy, cz] }; b the chunk's index along x, y, z.
 */
export async function zarrFrameChunk(url, b) {
  const { store, variable, time } = parseZarrFrame(url);
  const [chosen] = await zarrLevels(store, variable);
  const leading = frameIndices(store, chosen, time);
  const { array } = chosen;
  // the chunk holding the frame, and the frame's place in it (a chunk may hold several times)
  const chunkLeading = leading.map((index, n) => Math.floor(index / array.chunks[n]));
  const values = await array.chunk([...chunkLeading, b[2], b[1], b[0]]);
  const inner = array.chunks.slice(leading.length);
  const count = inner.reduce((x, y) => x * y, 1);
  const offset = leading.reduce(
    (sum, index, n) => sum * array.chunks[n] + (index % array.chunks[n]),
    0,
  );
  const frame = values.subarray(offset * count, (offset + 1) * count);
  return { codes: codesOf(frame, store, variable, chosen), shape: [...inner].reverse() };
}

/** The indices before a frame's (z, y, x): [t] of a (t, z, y, x) array, none of a volume. */
function frameIndices(store, chosen, time) {
  const dimensions = chosen.array.shape.length;
  if (dimensions !== 3 && dimensions !== 4)
    throw new Error(
      `${store}/${chosen.path}: a scalar's frames are (t, z, y, x) or (z, y, x), not ${dimensions}-dimensional`,
    );
  return dimensions === 4 ? [time] : [];
}

/** A level's values as codes: codes already, or values coded over the variable's range. */
function codesOf(values, store, variable, { array, path }) {
  if (values instanceof Uint8Array) return values;
  // values, not codes: coded over the range the dataset gave; NaN and a CF missing value are
  // missing (not Zarr's fill value, which is 0 for many arrays whose zeros are data)
  const range = ranges.get(`${store}#${variable}`);
  if (!range) throw new Error(`${store}/${path}: its values need a range to be drawn`);
  const missing = [array.attributes.missing_value, array.attributes._FillValue]
    .map(Number)
    .filter(Number.isFinite);
  const codes = new Uint8Array(values.length);
  for (let n = 0; n < values.length; n++) {
    const value = Number(values[n]);
    codes[n] = missing.includes(value) ? 0 : encodeValue(value, range);
  }
  return codes;
}

async function readRoot(store) {
  let response = await fetch(`${store}/zarr.json`);
  // a v2 store: its group's attributes
  if (response.status === 404) response = await fetch(`${store}/.zattrs`);
  if (response.status === 404) return { attributes: {} };
  if (!response.ok) throw new Error(`cannot read the store ${store} (HTTP ${response.status})`);
  try {
    return await response.json();
  } catch {
    throw new Error(`${store}/zarr.json is not JSON`);
  }
}
