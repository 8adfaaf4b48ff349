// A scalar variable's values where the viewer's tools read them (the probe, the plots, their
// CSV): a voxel, a column (a profile) or a voxel through every frame. Exact where the dataset
// holds the values themselves: its values store (dataset.json `values`, float32 in chunks of whole
// columns, src/shared/dataset/README.md) or a foreign store's own arrays (xarray's, values
// already); else the frame's 8-bit codes decoded (frameVolume.js), with the step of one code
// said (`quantum`), so a readout can print the digits it has (src/shared/valueFormat.js).
import { openZarrArray } from '../shared/zarr/zarrArray.js';
import { FOREIGN_STORE_FORMAT } from '../shared/dataset/contract.js';
import { variableFrames } from '../shared/dataset/frames.js';
import { decodeValue } from '../shared/valueEncoding.js';
import { frameVolume } from './frameVolume.js';
import { codeQuantum } from '../shared/valueFormat.js';

// chunks kept per variable: a time series reads one a frame, the profile one more
const KEPT_CHUNKS = 24;

/**
 * @param {object} dataset the dataset (dataset.json, validated)
 * @param {URL | string} base the dataset folder's URL (ending in '/')
 * @param {string} variable a scalar variable's name
 * @returns {{ exact: boolean, quantum: number | null,
 *   column(t: number, i: number, j: number): Promise<Float64Array>,
 *   voxel(t: number, i: number, j: number, k: number): Promise<number>,
 *   series(i: number, j: number, k: number): Promise<Float64Array> }} values NaN where missing;
 *   quantum: the value step of one code where not exact (null where exact)
 */
export function openValues(dataset, base, variable) {
  const entry = dataset.variables[variable];
  if (entry?.kind !== 'scalar')
    throw new Error(`dataset.json: "${variable}" is not a scalar variable of the dataset`);
  const frames = dataset.times.length;
  const dimensions = dataset.grid.dimensions;
  const url = arrayUrl(dataset, base, variable);
  const column = url
    ? exactColumns(url, dimensions, frames, dataset.store?.format === FOREIGN_STORE_FORMAT)
    : codeColumns(dataset, base, variable);
  // (async: a bad index is a rejection, as a failed read is)
  const checked = async (t, i, j) => {
    checkIndex(t, frames, 't', variable);
    checkIndex(i, dimensions[0], 'i', variable);
    checkIndex(j, dimensions[1], 'j', variable);
    return column(t, i, j);
  };
  const voxel = async (t, i, j, k) => {
    checkIndex(k, dimensions[2], 'k', variable);
    return (await checked(t, i, j))[k];
  };
  return {
    exact: Boolean(url),
    quantum: url ? null : codeQuantum(entry.range),
    column: checked,
    voxel,
    async series(i, j, k) {
      const values = await Promise.all(Array.from({ length: frames }, (_, t) => voxel(t, i, j, k)));
      return Float64Array.from(values);
    },
  };
}

/** The URL of the variable's array of values, or null where the dataset has only its codes. */
function arrayUrl(dataset, base, variable) {
  if (dataset.store?.format === FOREIGN_STORE_FORMAT) return new URL(variable, base).href;
  const path = dataset.variables[variable].values;
  return dataset.values && path ? new URL(path, base).href : null;
}

/** Columns from a Zarr array of values (t, z, y, x), or (z, y, x) of one frame (a foreign one). */
function exactColumns(url, [nx, ny, nz], frames, foreign) {
  let opened = null;
  const array = () => {
    if (!opened) {
      opened = openZarrArray(url).then((values) => checkedArray(values, url, [nx, ny, nz], frames));
      // a failure is said once, and tried again next time
      opened.catch(() => (opened = null));
    }
    return opened;
  };
  const chunks = keptChunks(array);
  return async (t, i, j) => {
    const values = await array();
    const missing = foreign ? missingValues(values.attributes) : [];
    const leading = values.shape.length === 4 ? [t] : [];
    return columnOf(values, leading, i, j, nz, chunks, missing);
  };
}

/** The array, its shape that of the dataset's grid and frames, or an error naming it. */
function checkedArray(array, url, [nx, ny, nz], frames) {
  const shape = array.shape;
  const expected = shape.length === 3 && frames === 1 ? [nz, ny, nx] : [frames, nz, ny, nx];
  if (shape.join() !== expected.join())
    throw new Error(
      `${url}/zarr.json: shape [${shape.join(', ')}] where dataset.json's grid and times give [${expected.join(', ')}] (t, z, y, x); convert the dataset again`,
    );
  return array;
}

/** A chunk by its indices, the last few kept (a failed read is tried again next time). */
function keptChunks(array) {
  const kept = new Map();
  return async (indices) => {
    const key = indices.join('/');
    if (!kept.has(key)) {
      const chunk = array().then((values) => values.chunk(indices));
      chunk.catch(() => kept.delete(key));
      kept.set(key, chunk);
      while (kept.size > KEPT_CHUNKS) kept.delete(kept.keys().next().value);
    } else {
      // most recently used last
      const chunk = kept.get(key);
      kept.delete(key);
      kept.set(key, chunk);
    }
    return kept.get(key);
  };
}

/**
 * The nz values of column (i, j) at the `leading` indices ([t] or none) of an array whose last
 * three dimensions are (z, y, x), read chunk by chunk along z; NaN where missing (not finite, or
 * one of `missing`, a CF fill value).
 */
async function columnOf(array, leading, i, j, nz, chunkAt, missing = []) {
  const inner = array.chunks.slice(leading.length);
  const [cz, cy, cx] = inner;
  const chunkLeading = leading.map((index, n) => Math.floor(index / array.chunks[n]));
  const within = leading.reduce(
    (sum, index, n) => sum * array.chunks[n] + (index % array.chunks[n]),
    0,
  );
  const out = new Float64Array(nz);
  for (let bz = 0; bz * cz < nz; bz++) {
    const values = await chunkAt([...chunkLeading, bz, Math.floor(j / cy), Math.floor(i / cx)]);
    for (let z = 0; z < cz && bz * cz + z < nz; z++) {
      const value = Number(values[((within * cz + z) * cy + (j % cy)) * cx + (i % cx)]);
      out[bz * cz + z] = Number.isFinite(value) && !missing.includes(value) ? value : NaN;
    }
  }
  return out;
}

/** A foreign array's CF missing values (`missing_value`, `_FillValue`), as numbers. */
function missingValues(attributes) {
  return [attributes.missing_value, attributes._FillValue]
    .flat()
    .map(Number)
    .filter(Number.isFinite);
}

/** Columns from the frames' codes (atlas or store), decoded over the variable's range. */
function codeColumns(dataset, base, variable) {
  const { range } = dataset.variables[variable];
  const urls = variableFrames(dataset, variable).map((frame) => new URL(frame, base).href);
  const dimensions = dataset.grid.dimensions;
  return async (t, i, j) => {
    const frame = await frameVolume(urls[t], dataset.atlas, dimensions, [{ column: [i, j] }]);
    return Float64Array.from({ length: dimensions[2] }, (_, k) =>
      decodeValue(frame.code(i, j, k), range),
    );
  };
}

function checkIndex(index, count, name, variable) {
  if (!(Number.isInteger(index) && index >= 0 && index < count))
    throw new RangeError(`${variable}: ${name} = ${index} is outside 0 … ${count - 1}`);
}
