// A Zarr store written by others (xarray, zarr-python: v3 or v2, with the consolidated metadata
// xarray writes) opened as a Canyon dataset, without converting it: each data variable of three
// dimensions (z, y, x), or four with time first, becomes a scalar over the grid its coordinates
// span (regular x and y; z regular or uneven, as grid.levels); values become codes 1..255 as the
// frames are read (src/shared/zarr/zarrFrames.js), over a range given (`?range=NAME:LO:HI`) or
// that of the first frame. The store's folder name must end in `.zarr`.
import { openZarrArray, fromV2 } from './zarrArray.js';
import { setStoreRange } from './zarrFrames.js';

/**
 * @param {string} store the store's URL (its folder, ending in .zarr, no '/')
 * @param {object} [options] ranges ({ NAME: [low, high] } given by the address)
 * @returns {Promise<object>} a dataset as dataset.json would describe it, its frames in the store
 */
export async function storeAsDataset(store, { ranges = {} } = {}) {
  const arrays = await consolidated(store);
  const data = Object.entries(arrays).filter(([, meta]) => isVolume(meta));
  if (data.length === 0)
    throw new Error(
      `${store}: no variable of three dimensions (z, y, x), or four with time first, to draw`,
    );
  const [, first] = data[0];
  const dimensions = first.dimension_names ?? [];
  const [zName, yName, xName] = dimensions.slice(-3);
  const [nz, ny, nx] = first.shape.slice(-3);
  const coordinate = async (name, size) => {
    const meta = arrays[name];
    if (meta?.shape?.length !== 1 || meta.shape[0] !== size) return null;
    const scale = metresPer(meta.attributes?.units, `${store}/${name}`);
    return Array.from(await values(store, name)).map((v) => Number(v) * scale);
  };
  const axes = await Promise.all(
    [
      [xName, nx],
      [yName, ny],
      [zName, nz],
    ].map(([name, size]) => coordinate(name, size)),
  );
  const grid = gridOf(axes, [nx, ny, nz], store);
  const timeName = first.shape.length === 4 ? dimensions[0] : null;
  const times = timeName ? await timesOf(store, arrays, timeName, first.shape[0]) : [0];
  const variables = {};
  for (const [name, meta] of data) {
    if (meta.shape.slice(-3).join() !== first.shape.slice(-3).join()) continue;
    // a name is part of each frame's URL and of the address: letters, digits, _ and - only
    if (!/^[A-Za-z_][\w-]*$/.test(name)) continue;
    const range = ranges[name] ?? (await firstFrameRange(store, name, meta));
    setStoreRange(store, name, range);
    variables[name] = {
      kind: 'scalar',
      units: meta.attributes?.units ?? '',
      longName: meta.attributes?.long_name ?? name,
      range,
      encoding: 'uint8',
      missing: 0,
    };
  }
  if (Object.keys(variables).length === 0)
    throw new Error(
      `${store}: no variable to draw with a name of letters, digits, _ and - (found ${data.map(([name]) => name).join(', ')})`,
    );
  return {
    format: 'canyon-dataset',
    version: 1,
    name: decodeURIComponent(store.split('/').pop()),
    grid,
    times,
    variables,
    // the store is the dataset's folder itself: its frames are #NAME/T there
    store: { path: '', format: 'foreign-zarr', levels: 1 },
  };
}

// lengths in metres per unit, as CF writes them
const METRES = {
  m: 1,
  metre: 1,
  meter: 1,
  metres: 1,
  meters: 1,
  km: 1000,
  kilometre: 1000,
  kilometer: 1000,
};

/**
 * Metres per unit of a coordinate: 1 without units; refused for angles (a latitude-longitude
 * grid) and anything else that is no length (pressure or sigma levels), which Canyon cannot place.
 */
function metresPer(units, where) {
  if (units === undefined || units === null || units === '') return 1;
  const scale = METRES[String(units).trim().toLowerCase()];
  if (scale === undefined)
    throw new Error(
      `${where} is in "${units}", not metres: Canyon draws grids in metres (project a latitude-longitude grid, or give heights rather than pressure or model levels)`,
    );
  return scale;
}

/** Each array's metadata by path (v3 metadata, v2's made v3-like), from the consolidated metadata. */
async function consolidated(store) {
  const v3 = await json(`${store}/zarr.json`);
  if (v3?.consolidated_metadata?.metadata) return v3.consolidated_metadata.metadata;
  const v2 = await json(`${store}/.zmetadata`);
  if (v2?.metadata) {
    const arrays = {};
    for (const [key, zarray] of Object.entries(v2.metadata)) {
      if (!key.endsWith('/.zarray')) continue;
      const name = key.slice(0, -'/.zarray'.length);
      arrays[name] = fromV2(zarray, v2.metadata[`${name}/.zattrs`] ?? {}, `${store}/${key}`);
    }
    return arrays;
  }
  throw new Error(
    `${store}: no consolidated metadata (zarr.json with consolidated_metadata, or .zmetadata): write it with xarray's to_zarr (consolidated=True, its default) or zarr.consolidate_metadata`,
  );
}

async function json(url) {
  const response = await fetch(url);
  if (!response.ok) return null;
  try {
    return await response.json();
  } catch {
    return null;
  }
}

function isVolume(meta) {
  const count = meta.shape?.length;
  return (
    meta.node_type === 'array' && (count === 3 || count === 4) && meta.shape.every((n) => n > 0)
  );
}

async function values(store, name) {
  const array = await openZarrArray(`${store}/${name}`);
  return array.all();
}

/** The grid of the coordinates: spacing from regular x and y, z regular or as levels. */
function gridOf([x, y, z], dimensions, store) {
  const step = (axis, name) => {
    if (!axis || axis.length < 2) return { spacing: 1, start: 0 };
    const d = axis[1] - axis[0];
    const regular = axis.every(
      (v, n) => n === 0 || Math.abs(v - axis[n - 1] - d) <= 1e-6 * Math.abs(d),
    );
    if (!regular || !(d > 0))
      throw new Error(
        `${store}: the ${name} coordinate is not regular and increasing; Canyon draws regular x and y`,
      );
    return { spacing: d, start: axis[0] - d / 2 };
  };
  const [sx, sy] = [step(x, 'x'), step(y, 'y')];
  const grid = {
    dimensions,
    spacing: [sx.spacing, sy.spacing, 1],
    origin: [sx.start, sy.start, 0],
  };
  if (!z || z.length < 2) return grid;
  const dz = z[1] - z[0];
  if (z.every((v, n) => n === 0 || Math.abs(v - z[n - 1] - dz) <= 1e-6 * Math.abs(dz))) {
    grid.spacing[2] = dz;
    grid.origin[2] = z[0] - dz / 2;
    return grid;
  }
  // uneven layers: their centres above the bottom face, half the first layer below the first
  const bottom = z[0] - (z[1] - z[0]) / 2;
  grid.origin[2] = bottom;
  grid.levels = z.map((v) => v - bottom);
  grid.spacing[2] = grid.levels.at(-1) / z.length;
  return grid;
}

/** The times in seconds: a time coordinate in CF units of seconds, minutes, hours or days. */
async function timesOf(store, arrays, name, count) {
  const meta = arrays[name];
  if (meta?.shape?.length !== 1) return Array.from({ length: count }, (_, n) => n);
  const raw = Array.from(await values(store, name)).map(Number);
  const unit = /^(second|minute|hour|day)s?\b/i
    .exec(meta.attributes?.units ?? '')?.[1]
    ?.toLowerCase();
  const scale = { second: 1, minute: 60, hour: 3600, day: 86400 }[unit] ?? 1;
  return raw.map((v) => (v - raw[0]) * scale);
}

/** The finite values' [min, max] of a variable's first frame. */
async function firstFrameRange(store, name, meta) {
  const array = await openZarrArray(`${store}/${name}`);
  const volume = await array.volume(meta.shape.length === 4 ? [0] : []);
  let [low, high] = [Infinity, -Infinity];
  for (const value of volume) {
    const v = Number(value);
    if (!Number.isFinite(v) || v === Number(array.attributes._FillValue)) continue;
    if (v < low) low = v;
    if (v > high) high = v;
  }
  if (!(low <= high)) throw new Error(`${store}/${name}: its first frame has no finite value`);
  return low === high ? [low, low + 1] : [low, high];
}
