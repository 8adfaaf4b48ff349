// Opens a NetCDF file of either family behind one small interface: classic NetCDF-3 (CDF-1, CDF-2
// and CDF-5, read by their byte offsets in netcdf3File.js) and HDF5-based NetCDF-4 (read with
// h5wasm, by hyperslab). Both read only the values asked for, so one time step of a large file
// costs the memory of that time step. Everything above this file sees dimensions, variables with
// plain attribute objects, and typed arrays in C order.
import fs from 'node:fs';
import { InputError } from '../../support/InputError.js';
import { openNetcdf3 } from './netcdf3File.js';
import { printable, printablePath } from '../../io/printable.js';

const HDF5_SIGNATURE = [0x89, 0x48, 0x44, 0x46];
/** Attributes that belong to the HDF5 encoding of NetCDF-4, not to the data. */
/** The most a NetCDF-4 read takes through the WebAssembly heap at once. */
const SLAB_BYTES = 16 * 2 ** 20;
const INTERNAL_ATTRIBUTES = /^(_Netcdf4|_nc3_strict|DIMENSION_LIST|REFERENCE_LIST|CLASS|NAME)/;

/**
 * @typedef {{ name: string, dimensions: string[], shape: number[], attributes: Record<string, any>, type: string }} NetcdfVariable
 * @typedef {{ format: string, file: string, dimensions: Map<string, number>, variables: Map<string, NetcdfVariable>,
 *   attributes: Record<string, any>, read(name: string, fixed?: Record<number, number>, ranges?: Record<number, [number, number]>): ArrayLike<any>,
 *   chunkLength?(name: string, axis: number): number, close(): void }} NetcdfFile
 */

/** @returns {Promise<NetcdfFile>} */
export async function openNetcdf(file) {
  let head;
  try {
    const fd = fs.openSync(file, 'r');
    head = Buffer.alloc(8);
    fs.readSync(fd, head, 0, 8, 0);
    fs.closeSync(fd);
  } catch (error) {
    throw new InputError(
      `${printablePath(file)}: cannot open (${error.code}); check the path before the ':'`,
    );
  }
  if (head.toString('latin1', 0, 3) === 'CDF') return openNetcdf3(file);
  if (HDF5_SIGNATURE.every((byte, n) => head[n] === byte)) return openHdf5(file);
  throw new InputError(
    `${printablePath(file)}: not a NetCDF file (neither a CDF nor an HDF5 signature)`,
  );
}

async function openHdf5(file) {
  const { default: h5wasm } = await import('h5wasm/node');
  // HDF5's errors as exceptions, not its diagnostics printed on stderr
  (await h5wasm.ready).activate_throwing_error_handler();
  let h5 = null;
  try {
    h5 = new h5wasm.File(file, 'r');
    return hdf5File(file, h5);
  } catch (error) {
    h5?.close();
    throw hdf5Error(file, error);
  }
}

/**
 * An error of HDF5 said in one line: its innermost cause (HDF5 lists the calls that failed,
 * outermost first), naming the file.
 */
function hdf5Error(file, error, variable = null) {
  if (error.name === 'InputError') return error;
  const causes = String(error.message)
    .split('\n')
    .map((line) => /#\d+: .* in [\w.]+\(\): (.*)$/.exec(line)?.[1])
    .filter(Boolean);
  const cause = printable(causes.at(-1) ?? String(error.message).split('\n')[0], 120);
  return new InputError(
    `${printablePath(file)}: cannot read ${variable ? `variable "${printable(variable)}" ` : ''}as ` +
      `NetCDF-4/HDF5 (${cause}); the file is corrupt or truncated: copy or write it again`,
  );
}

function hdf5File(file, h5) {
  const dimensions = new Map();
  const variables = new Map();
  for (const name of h5.keys()) {
    const item = h5.get(name);
    if (item?.type !== 'Dataset') continue;
    const shape = item.shape ?? [];
    const isScale = item.attrs.CLASS && String(item.attrs.CLASS.value) === 'DIMENSION_SCALE';
    const names = shape.map((size, axis) => {
      // a dimension scale (a coordinate variable) is its own dimension
      if (isScale && shape.length === 1) return name;
      let scale = [];
      try {
        scale = item.get_attached_scales(axis);
      } catch {
        // a dataset without dimension scales
      }
      return scale.length > 0 ? scale[0].replace(/^\//, '') : `phony_dim_${axis}`;
    });
    names.forEach((dimension, axis) => dimensions.set(dimension, shape[axis]));
    const attributes = {};
    for (const [key, attribute] of Object.entries(item.attrs)) {
      if (INTERNAL_ATTRIBUTES.test(key)) continue;
      attributes[key] = plainValue(attribute.value);
    }
    // a dimension scale that is "a netCDF dimension but not a netCDF variable" is no coordinate
    const label = item.attrs.NAME ? String(item.attrs.NAME.value) : '';
    if (label.startsWith('This is a netCDF dimension but not a netCDF variable')) continue;
    variables.set(name, {
      name,
      dimensions: names,
      shape,
      attributes,
      type: item.dtype,
      dataset: item,
    });
  }
  const attributes = {};
  for (const [key, attribute] of Object.entries(h5.attrs)) {
    if (!INTERNAL_ATTRIBUTES.test(key)) attributes[key] = plainValue(attribute.value);
  }
  return {
    format: 'netcdf-4',
    file,
    dimensions,
    variables,
    attributes,
    read(name, fixed = {}, ranges = {}) {
      const variable = variables.get(name);
      let data;
      try {
        data =
          variable.shape.length === 0
            ? variable.dataset.value
            : readSlabs(variable.dataset, variable.shape, fixed, ranges);
      } catch (error) {
        throw hdf5Error(file, error, name);
      }
      if (typeof data === 'string' || Array.isArray(data)) return data;
      if (data instanceof BigInt64Array || data instanceof BigUint64Array)
        return Float64Array.from(data, Number);
      return data;
    },
    /** The run of indices along `axis` that is decompressed at once (1 when uncompressed). */
    chunkLength(name, axis) {
      const { dataset } = variables.get(name);
      const { chunks } = dataset.metadata;
      return dataset.filters.length > 0 && chunks ? chunks[axis] : 1;
    },
    close() {
      h5.close();
    },
  };
}

/**
 * A hyperslab of a dataset (the axes in `fixed` held at one index, those in `ranges` cut to
 * [start, end)), read in slabs along its first axis taken whole: h5wasm copies what it reads through the WebAssembly heap, which never
 * shrinks, so a frame read at once would keep a frame's worth of memory there. A compressed
 * dataset is cut at its chunks' edges, so that no chunk is decompressed twice.
 */
function readSlabs(dataset, shape, fixed, cut = {}) {
  const ranges = shape.map((size, axis) =>
    axis in fixed ? [fixed[axis], fixed[axis] + 1] : (cut[axis] ?? [0, size]),
  );
  const counts = ranges.map(([start, end]) => end - start);
  const axis = counts.findIndex((count, n) => !(n in fixed) && count > 1);
  const { size: bytes, chunks } = dataset.metadata;
  const values = counts.reduce((product, count) => product * count, 1);
  if (axis < 0 || values * bytes <= SLAB_BYTES) return dataset.slice(ranges);
  const perIndex = values / counts[axis];
  const along = dataset.filters.length > 0 && chunks ? chunks[axis] : 1;
  const step = Math.max(1, Math.floor(SLAB_BYTES / (perIndex * bytes * along))) * along;
  const [first, last] = ranges[axis];
  let out = null;
  // (slabs start at multiples of the step, so that a chunked axis is cut at its chunks' edges)
  for (let start = first; start < last; start = (Math.floor(start / step) + 1) * step) {
    ranges[axis] = [start, Math.min((Math.floor(start / step) + 1) * step, last)];
    const slab = dataset.slice(ranges);
    if (!ArrayBuffer.isView(slab)) return dataset.slice(ranges.with(axis, [first, last]));
    out ??= new slab.constructor(values);
    out.set(slab, (start - first) * perIndex);
  }
  return out;
}

function plainValue(value) {
  if (ArrayBuffer.isView(value) && value.length === 1) return Number(value[0]);
  if (ArrayBuffer.isView(value)) return Array.from(value, Number);
  return value;
}
