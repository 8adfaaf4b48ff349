// Opens a NetCDF file of either family behind one small interface: classic NetCDF-3 (CDF-1 and
// CDF-2, read with netcdfjs) and HDF5-based NetCDF-4 (read with h5wasm, which reads only the
// hyperslab asked for). Everything above this file sees dimensions, variables with plain
// attribute objects, and typed arrays in C order.
import fs from 'node:fs';
import { NetCDFReader } from 'netcdfjs';
import { InputError } from '../../lib/InputError.js';

const HDF5_SIGNATURE = [0x89, 0x48, 0x44, 0x46];
/** Attributes that belong to the HDF5 encoding of NetCDF-4, not to the data. */
const INTERNAL_ATTRIBUTES = /^(_Netcdf4|_nc3_strict|DIMENSION_LIST|REFERENCE_LIST|CLASS|NAME)/;

/**
 * @typedef {{ name: string, dimensions: string[], shape: number[], attributes: Record<string, any>, type: string }} NetcdfVariable
 * @typedef {{ format: string, file: string, dimensions: Map<string, number>, variables: Map<string, NetcdfVariable>,
 *   attributes: Record<string, any>, read(name: string, fixed?: Record<number, number>): ArrayLike<any>, close(): void }} NetcdfFile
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
    throw new InputError(`${file}: cannot open (${error.code}); check the path before the ':'`);
  }
  if (head.toString('latin1', 0, 4) === 'CDF\x05') {
    // netcdfjs reads CDF-1 and CDF-2 only
    throw new InputError(
      `${file}: NetCDF-3 64-bit data (CDF-5) is not read yet; rewrite it as NetCDF-4 with ` +
        `nccopy -k nc4 ${file} OUT.nc`,
    );
  }
  if (head.toString('latin1', 0, 3) === 'CDF') return openClassic(file);
  if (HDF5_SIGNATURE.every((byte, n) => head[n] === byte)) return openHdf5(file);
  throw new InputError(`${file}: not a NetCDF file (neither a CDF nor an HDF5 signature)`);
}

function openClassic(file) {
  let reader;
  try {
    reader = new NetCDFReader(fs.readFileSync(file));
  } catch (error) {
    throw new InputError(`${file}: cannot read as NetCDF-3 (${error.message})`);
  }
  const records = reader.header.recordDimension;
  const dimensionNames = reader.dimensions.map((dimension) => dimension.name);
  const dimensions = new Map(
    reader.dimensions.map((dimension, id) => [
      dimension.name,
      id === records?.id ? records.length : dimension.size,
    ]),
  );
  const variables = new Map();
  for (const variable of reader.variables) {
    const names = variable.dimensions.map((id) => dimensionNames[id]);
    variables.set(variable.name, {
      name: variable.name,
      dimensions: names,
      shape: names.map((name) => dimensions.get(name)),
      attributes: Object.fromEntries(variable.attributes.map((a) => [a.name, a.value])),
      type: variable.type,
    });
  }
  const attributes = Object.fromEntries(reader.globalAttributes.map((a) => [a.name, a.value]));
  let decoded = null;
  return {
    format: 'netcdf-3',
    file,
    dimensions,
    variables,
    attributes,
    read(name, fixed = {}) {
      const variable = variables.get(name);
      if (variable.type === 'char') return reader.getDataVariable(name);
      // netcdfjs decodes a whole variable at once: keep the last one, so that reading its time
      // steps one by one decodes it once, not once per step
      if (decoded?.name !== name) {
        let data = reader.getDataVariable(name);
        // record variables come as one array per record
        if (data.length > 0 && typeof data[0] === 'object' && data[0] !== null) data = data.flat();
        decoded = { name, data: Float64Array.from(data) };
      }
      return hyperslab(decoded.data, variable.shape, fixed);
    },
    close() {},
  };
}

async function openHdf5(file) {
  const { default: h5wasm } = await import('h5wasm/node');
  await h5wasm.ready;
  let h5;
  try {
    h5 = new h5wasm.File(file, 'r');
  } catch (error) {
    throw new InputError(`${file}: cannot read as NetCDF-4/HDF5 (${error.message})`);
  }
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
    read(name, fixed = {}) {
      const variable = variables.get(name);
      const ranges = variable.shape.map((_, axis) =>
        axis in fixed ? [fixed[axis], fixed[axis] + 1] : [],
      );
      const data =
        variable.shape.length === 0 ? variable.dataset.value : variable.dataset.slice(ranges);
      if (typeof data === 'string' || Array.isArray(data)) return data;
      if (data instanceof BigInt64Array || data instanceof BigUint64Array)
        return Float64Array.from(data, Number);
      return data;
    },
    close() {
      h5.close();
    },
  };
}

function plainValue(value) {
  if (ArrayBuffer.isView(value) && value.length === 1) return Number(value[0]);
  if (ArrayBuffer.isView(value)) return Array.from(value, Number);
  return value;
}

/** The part of a C-order array with some axes fixed to one index (those axes are dropped). */
export function hyperslab(data, shape, fixed) {
  const axes = Object.keys(fixed).map(Number);
  if (axes.length === 0) return data;
  const strides = shape.map((_, axis) => shape.slice(axis + 1).reduce((a, b) => a * b, 1));
  const kept = shape.map((_, axis) => axis).filter((axis) => !(axis in fixed));
  const base = axes.reduce((sum, axis) => sum + fixed[axis] * strides[axis], 0);
  const count = kept.reduce((product, axis) => product * shape[axis], 1);
  const out = new data.constructor(count);
  const index = new Array(kept.length).fill(0);
  for (let n = 0; n < count; n++) {
    let offset = base;
    for (let a = 0; a < kept.length; a++) offset += index[a] * strides[kept[a]];
    out[n] = data[offset];
    for (let a = kept.length - 1; a >= 0; a--) {
      if (++index[a] < shape[kept[a]]) break;
      index[a] = 0;
    }
  }
  return out;
}
