// A Zarr store written by others (xarray, zarr-python: v3 or v2, with the consolidated metadata
// xarray writes) opened as a Canyon dataset, without converting it: each data variable of three
// dimensions (z, y, x), or four with time first, becomes a scalar over the grid its coordinates
// span (regular x and y; z regular or uneven, as grid.levels; all three increasing); values
// become codes 1..255 as the frames are read (src/shared/zarr/zarrFrames.js), over a range given
// (`?range=NAME:LO:HI`) or that of the first frame. The store's folder name must end in `.zarr`.
// Its metadata is a stranger's JSON: read by own keys only, its attributes checked, and the
// dataset made of it validated by the contract like any dataset.json, so that a hostile or odd
// store ends in one message naming the store and the key, never in a TypeError or a wrong picture.
import { openZarrArray, fromV2 } from './zarrArray.js';
import { setStoreRange } from './zarrFrames.js';
import { FOREIGN_STORE_FORMAT, newDataset, validateDataset } from '../dataset/contract.js';

/**
 * @param {string} store the store's URL (its folder, ending in .zarr, no '/')
 * @param {object} [options] ranges ({ NAME: [low, high] } given by the address)
 * @returns {Promise<object>} a dataset as dataset.json would describe it, its frames in the store
 * @throws {Error} naming the store (a DatasetError where the contract refuses the dataset)
 */
export async function storeAsDataset(store, { ranges = {} } = {}) {
  try {
    return await datasetOf(store, ranges);
  } catch (error) {
    // a last guard: whatever the checks below missed still names the store
    if (!(error instanceof TypeError)) throw error;
    throw new Error(`${store}: cannot be read as a Zarr store (${error.message})`, {
      cause: error,
    });
  }
}

async function datasetOf(store, ranges) {
  const arrays = await consolidated(store);
  const data = volumesOf(arrays, store);
  const [, first] = data[0];
  const dimensions = dimensionNames(first);
  const [zName, yName, xName] = dimensions.slice(-3);
  const [nz, ny, nx] = first.shape.slice(-3);
  const coordinate = async (name, size) => {
    const meta = own(arrays, name);
    if (meta?.shape?.length !== 1 || meta.shape[0] !== size) return null;
    const where = `${store}/${name}`;
    const scale = metresPer(textAttribute(meta, 'units', where), where);
    return Array.from(await values(store, name)).map((v) => Number(v) * scale);
  };
  const axes = await Promise.all(
    [
      [xName, nx],
      [yName, ny],
      [zName, nz],
    ].map(([name, size]) => coordinate(name, size)),
  );
  const grid = gridOf(axes, [nx, ny, nz], store, [xName, yName, zName]);
  const timeName = first.shape.length === 4 ? dimensions[0] : null;
  const times = timeName ? await timesOf(store, arrays, timeName, first.shape[0]) : [0];
  const variables = await variablesOf(store, data, first, ranges);
  const dataset = validateDataset(
    newDataset(folderName(store), {
      grid,
      times,
      variables,
      // the store is the dataset's folder itself: its frames are #NAME/T there
      store: { path: '', format: FOREIGN_STORE_FORMAT, levels: 1 },
    }),
    store,
  );
  // the ranges the frames are coded over, once the contract has accepted them
  for (const [name, variable] of Object.entries(dataset.variables))
    setStoreRange(store, name, variable.range);
  return dataset;
}

/** The data variables to draw, [[name, metadata]]: volumes, their attributes checked. */
function volumesOf(arrays, store) {
  const data = Object.entries(arrays).filter(([, meta]) => isVolume(meta));
  if (data.length === 0)
    throw new Error(
      `${store}: no variable of three dimensions (z, y, x), or four with time first, to draw`,
    );
  for (const [name, meta] of data) {
    // a variable's name becomes a key of `variables`: none that every object already has
    if (name === '__proto__' || name in Object.prototype)
      throw new Error(
        `${store}/${name}: a variable may not be named "${name}" (a name every JavaScript object has); rename it in the store (xarray: ds.rename({"${name}": "other"}))`,
      );
    checkAttributes(meta, `${store}/${name}`);
  }
  return data;
}

/** The scalars of the variables over the first one's grid, each with its range. */
async function variablesOf(store, data, first, ranges) {
  const variables = new Map();
  for (const [name, meta] of data) {
    if (meta.shape.slice(-3).join() !== first.shape.slice(-3).join()) continue;
    // a name is part of each frame's URL and of the address: letters, digits, _ and - only
    if (!/^[A-Za-z_][\w-]*$/.test(name)) continue;
    const where = `${store}/${name}`;
    const range = own(ranges, name) ?? (await firstFrameRange(store, name, meta));
    variables.set(name, {
      kind: 'scalar',
      units: textAttribute(meta, 'units', where) ?? '',
      longName: textAttribute(meta, 'long_name', where) ?? name,
      range,
      encoding: 'uint8',
      missing: 0,
    });
  }
  if (variables.size === 0)
    throw new Error(
      `${store}: no variable to draw with a name of letters, digits, _ and - (found ${data.map(([name]) => name).join(', ')})`,
    );
  return Object.fromEntries(variables);
}

/** The value of an object's own key (never one every object inherits, such as `constructor`). */
function own(object, key) {
  return isObject(object) && typeof key === 'string' && Object.hasOwn(object, key)
    ? object[key]
    : undefined;
}

function isObject(value) {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** A text attribute (units, long_name): absent, a text, or a number written as one; else refused. */
function textAttribute(meta, key, where) {
  const value = own(meta.attributes, key);
  if (value === undefined || value === null) return undefined;
  if (typeof value === 'string') return value;
  if (Number.isFinite(value)) return String(value);
  throw new Error(`${where}: its attribute "${key}" must be a text; found ${shown(value)}`);
}

/** Refuses attributes Canyon reads that are no text (units, long_name) or no number (fills). */
function checkAttributes(meta, where) {
  textAttribute(meta, 'units', where);
  textAttribute(meta, 'long_name', where);
  checkFills(meta.attributes, where);
}

/** `_FillValue` and `missing_value`: numbers or texts ("NaN"), or lists of them, or absent. */
function checkFills(attributes, where) {
  const plain = (v) => v === null || typeof v === 'number' || typeof v === 'string';
  for (const key of ['_FillValue', 'missing_value']) {
    const value = own(attributes, key);
    if (value === undefined || plain(value) || (Array.isArray(value) && value.every(plain)))
      continue;
    throw new Error(`${where}: its attribute "${key}" must be a number; found ${shown(value)}`);
  }
}

/** A short, printable account of a stranger's value. */
function shown(value) {
  const text = JSON.stringify(value) ?? String(value);
  return text.length > 80 ? `${text.slice(0, 77)}…` : text;
}

/** The store's folder name, for titles (its URL's last part, decoded where it can be). */
function folderName(store) {
  const last = store.split('/').pop();
  try {
    return decodeURIComponent(last);
  } catch {
    return last;
  }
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
  if (units === undefined || units === '') return 1;
  const scale = own(METRES, units.trim().toLowerCase());
  if (scale === undefined)
    throw new Error(
      `${where} is in "${units}", not metres: Canyon draws grids in metres (project a latitude-longitude grid, or give heights rather than pressure or model levels)`,
    );
  return scale;
}

/**
 * Each array's metadata by path (v3 metadata, v2's made v3-like), from the consolidated metadata:
 * an object read by its own keys only (own()).
 */
async function consolidated(store) {
  const v3 = await json(`${store}/zarr.json`);
  const metadata = v3?.consolidated_metadata?.metadata;
  if (isObject(metadata)) return metadata;
  const v2 = await json(`${store}/.zmetadata`);
  if (isObject(v2?.metadata)) {
    const arrays = Object.create(null);
    for (const [key, zarray] of Object.entries(v2.metadata)) {
      if (!key.endsWith('/.zarray') || !isObject(zarray)) continue;
      const name = key.slice(0, -'/.zarray'.length);
      const zattrs = own(v2.metadata, `${name}/.zattrs`);
      arrays[name] = fromV2(zarray, isObject(zattrs) ? zattrs : {}, `${store}/${key}`);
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
  const shape = isObject(meta) ? meta.shape : null;
  return (
    meta?.node_type === 'array' &&
    Array.isArray(shape) &&
    (shape.length === 3 || shape.length === 4) &&
    shape.every((n) => Number.isSafeInteger(n) && n > 0)
  );
}

/** A variable's dimension names (texts), or none when the store gives no list of texts. */
function dimensionNames(meta) {
  const names = meta.dimension_names;
  return Array.isArray(names) && names.every((name) => typeof name === 'string') ? names : [];
}

async function values(store, name) {
  const array = await openZarrArray(`${store}/${name}`);
  return array.all();
}

/**
 * The grid of the coordinates (x, y, z in metres, or null where there is none): spacing from
 * regular x and y, z regular or as levels.
 */
function gridOf(axes, dimensions, store, names) {
  axes.forEach((axis, n) => checkIncreasing(axis, `${store}/${names[n]}`, 'xyz'[n]));
  const [x, y, z] = axes;
  const step = (axis, name) => {
    if (!axis || axis.length < 2) return { spacing: 1, start: 0 };
    const d = axis[1] - axis[0];
    if (!axis.every((v, n) => n === 0 || Math.abs(v - axis[n - 1] - d) <= 1e-6 * d))
      throw new Error(
        `${store}/${name}: the coordinate is not regular; Canyon draws regular x and y (interpolate the store onto a regular grid)`,
      );
    return { spacing: d, start: axis[0] - d / 2 };
  };
  const [sx, sy] = [step(x, names[0]), step(y, names[1])];
  const grid = {
    dimensions,
    spacing: [sx.spacing, sy.spacing, 1],
    origin: [sx.start, sy.start, 0],
  };
  if (!z || z.length < 2) return grid;
  const dz = z[1] - z[0];
  if (z.every((v, n) => n === 0 || Math.abs(v - z[n - 1] - dz) <= 1e-6 * dz)) {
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

/**
 * Refuses a coordinate that is not finite and strictly increasing: Canyon draws x east, y north
 * and z up, cell 0 first, so a decreasing one (y from north to south, z from the top down) would
 * be drawn mirrored, or with a negative spacing.
 */
function checkIncreasing(axis, where, role) {
  if (!axis || axis.length < 2) return;
  if (axis.every((v, n) => Number.isFinite(v) && (n === 0 || v > axis[n - 1]))) return;
  const name = where.split('/').pop();
  if (axis.every((v, n) => Number.isFinite(v) && (n === 0 || v < axis[n - 1])))
    throw new Error(
      `${where}: the ${role} coordinate decreases (from ${axis[0]} to ${axis.at(-1)} m); Canyon draws ${role} increasing (${{ x: 'east', y: 'north', z: 'up' }[role]}): write the store with it increasing (xarray: ds.sortby("${name}").to_zarr(…))`,
    );
  const bad = axis.findIndex((v, n) => !Number.isFinite(v) || (n > 0 && !(v > axis[n - 1])));
  throw new Error(
    `${where}: the ${role} coordinate is not finite and strictly increasing (${axis[bad]} at index ${bad}); Canyon draws ${role} increasing`,
  );
}

/** The times in seconds: a time coordinate in CF units of seconds, minutes, hours or days. */
async function timesOf(store, arrays, name, count) {
  const meta = own(arrays, name);
  if (meta?.shape?.length !== 1 || meta.shape[0] !== count)
    return Array.from({ length: count }, (_, n) => n);
  const units = textAttribute(meta, 'units', `${store}/${name}`) ?? '';
  const raw = Array.from(await values(store, name)).map(Number);
  const unit = /^(second|minute|hour|day)s?\b/i.exec(units)?.[1]?.toLowerCase();
  const scale = { second: 1, minute: 60, hour: 3600, day: 86400 }[unit] ?? 1;
  return raw.map((v) => (v - raw[0]) * scale);
}

/** The finite values' [min, max] of a variable's first frame. */
async function firstFrameRange(store, name, meta) {
  const array = await openZarrArray(`${store}/${name}`);
  // the array's own zarr.json, which may say other than the consolidated metadata
  checkFills(array.attributes, `${store}/${name}`);
  const fill = Number(own(array.attributes, '_FillValue'));
  const volume = await array.volume(meta.shape.length === 4 ? [0] : []);
  let [low, high] = [Infinity, -Infinity];
  for (const value of volume) {
    const v = Number(value);
    if (!Number.isFinite(v) || v === fill) continue;
    if (v < low) low = v;
    if (v > high) high = v;
  }
  if (!(low <= high)) throw new Error(`${store}/${name}: its first frame has no finite value`);
  return low === high ? [low, low + 1] : [low, high];
}
