// A frame of a variable in a dataset's Zarr store (src/shared/dataset/README.md, "store"), named
// by one URL so that the frames of a store go wherever PNG atlas URLs go (VolumeData.setFrames,
// the viewer's tools): `<store>.zarr#<variable>/<frame index>`. Its levels of detail are the
// store's OME-Zarr multiscales for that variable, finest first (level 0 the grid, each next
// half). Opened arrays are kept per store, so each zarr.json is read once.
import { openZarrArray } from './zarrArray.js';

const FRAME = /^(.*\.zarr)\/?#([A-Za-z_][\w-]*)\/(\d+)$/;
const stores = new Map();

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
      if (!scale) throw new Error(`${store}: its multiscales name no variable "${variable}"`);
      return Promise.all(
        scale.datasets.map(async ({ path }) => {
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
  if (chosen.array.shape.length !== 4)
    throw new Error(
      `${store}/${chosen.path}: a scalar's frames are (t, z, y, x), not ${chosen.array.shape.length}-dimensional`,
    );
  return { codes: await chosen.array.volume([time]), dimensions: chosen.dimensions };
}

async function readRoot(store) {
  const response = await fetch(`${store}/zarr.json`);
  if (!response.ok) throw new Error(`cannot read the store ${store} (HTTP ${response.status})`);
  try {
    return await response.json();
  } catch {
    throw new Error(`${store}/zarr.json is not JSON`);
  }
}
