// Reads Zarr arrays over HTTP (or any fetch), as Canyon's converter writes them and as
// zarr-python and xarray do: v3 (zarr.json) and v2 (.zarray, .zattrs), regular chunk grids, C
// order, either byte order; compressed with gzip or zlib (inflated by the platform's
// DecompressionStream), zstd (fzstd) or blosc (blosc.js; xarray's defaults), or not at all; integer
// and float values. A chunk that is not there is the fill value, as the specification says.
// Shared by the renderer (frames on the GPU) and the viewer's tools (a frame's codes). Every
// chunk is bounded (frameBounds.js): its shape by MAX_CHUNK_BYTES before anything is allocated,
// its decompression by the chunk's own size; in a page the decompression runs in workers
// (chunkDecoder.js), so that no chunk holds the page's thread.

import { COMPRESSORS, decodeChunk } from './chunkCodecs.js';
import { checkDecodedSize, MAX_CHUNK_BYTES, MAX_VOLUME_VOXELS } from '../frameBounds.js';

// the most values of a one-dimensional array read whole (a coordinate)
const MAX_COORDINATES = 2 ** 24;

const TYPES = {
  uint8: Uint8Array,
  int8: Int8Array,
  uint16: Uint16Array,
  int16: Int16Array,
  uint32: Uint32Array,
  int32: Int32Array,
  float32: Float32Array,
  float64: Float64Array,
  int64: BigInt64Array,
  uint64: BigUint64Array,
};
// v2's dtypes ("<f4", "|u1", ">i2") as v3's data types
const V2_TYPES = {
  u1: 'uint8',
  i1: 'int8',
  u2: 'uint16',
  i2: 'int16',
  u4: 'uint32',
  i4: 'int32',
  f4: 'float32',
  f8: 'float64',
  i8: 'int64',
  u8: 'uint64',
};

/** The bytes at a URL, or null where there are none (404: a chunk never written). */
async function fetchBytes(url) {
  const response = await fetch(url);
  if (response.status === 404) return null;
  if (!response.ok) throw new Error(`cannot read ${url} (HTTP ${response.status})`);
  return new Uint8Array(await response.arrayBuffer());
}

/** Decodes in workers in a page (loaded there only), in place elsewhere (Node, the tests). */
let pageDecoder = null;
function decodeInPage(bytes, compressors, expected, where) {
  if (typeof window === 'undefined' || typeof Worker === 'undefined')
    return decodeChunk(bytes, compressors, expected, where);
  pageDecoder ??= import('./chunkDecoder.js');
  return pageDecoder.then(({ decodeChunkOffThread }) =>
    decodeChunkOffThread(bytes, compressors, expected, where),
  );
}

/**
 * Opens the array whose folder is at `url` (ending without '/'): its zarr.json read and checked.
 * @returns {Promise<ZarrArray>}
 */
export async function openZarrArray(url, { read = fetchBytes } = {}) {
  const folder = url.replace(/\/+$/, '');
  const json = async (name) => {
    const bytes = await read(`${folder}/${name}`);
    if (!bytes) return null;
    try {
      return JSON.parse(new TextDecoder().decode(bytes));
    } catch {
      throw new Error(`${folder}/${name} is not JSON`);
    }
  };
  const metadata = await json('zarr.json');
  if (metadata) return new ZarrArray(folder, metadata, read);
  const v2 = await json('.zarray');
  if (!v2) throw new Error(`${folder}: no zarr.json or .zarray (not a Zarr array)`);
  return new ZarrArray(
    folder,
    fromV2(v2, (await json('.zattrs')) ?? {}, `${folder}/.zarray`),
    read,
  );
}

/** A v2 array's .zarray and .zattrs as the v3 metadata this reader takes. */
export function fromV2(zarray, zattrs, where) {
  const match = /^([<>|])([uif]\d)$/.exec(zarray.dtype ?? '');
  if (!match || !V2_TYPES[match[2]])
    throw new Error(`${where}: dtype "${zarray.dtype}" is not read`);
  if (zarray.order && zarray.order !== 'C')
    throw new Error(`${where}: order "${zarray.order}" is not read (C only)`);
  if (zarray.filters?.length)
    throw new Error(
      `${where}: filters (${zarray.filters.map((f) => f.id).join(', ')}) are not read`,
    );
  const compressor = zarray.compressor;
  return {
    zarr_format: 3,
    node_type: 'array',
    shape: zarray.shape,
    data_type: V2_TYPES[match[2]],
    chunk_grid: { name: 'regular', configuration: { chunk_shape: zarray.chunks } },
    chunk_key_encoding: {
      name: 'v2',
      configuration: { separator: zarray.dimension_separator ?? '.' },
    },
    fill_value: zarray.fill_value,
    codecs: [
      { name: 'bytes', configuration: { endian: match[1] === '>' ? 'big' : 'little' } },
      ...(compressor ? [{ name: compressor.id, configuration: compressor }] : []),
    ],
    attributes: zattrs,
    dimension_names: zattrs._ARRAY_DIMENSIONS ?? null,
  };
}

export class ZarrArray {
  constructor(folder, metadata, read) {
    const where = `${folder}/zarr.json`;
    if (metadata.zarr_format !== 3 || metadata.node_type !== 'array')
      throw new Error(`${where}: not a Zarr v3 array (zarr_format 3, node_type "array")`);
    if (metadata.chunk_grid?.name !== 'regular')
      throw new Error(
        `${where}: chunk_grid "${metadata.chunk_grid?.name}" is not read (regular only)`,
      );
    this.Type = TYPES[metadata.data_type];
    if (!this.Type) throw new Error(`${where}: data_type "${metadata.data_type}" is not read`);
    this.folder = folder;
    this.read = read;
    this.shape = checkedShape(metadata.shape, where);
    this.chunks = checkedChunks(metadata.chunk_grid.configuration?.chunk_shape, this, where);
    this.fill = fillValue(metadata.fill_value, this.Type, where);
    this.dimensions = metadata.dimension_names ?? null;
    this.attributes = metadata.attributes ?? {};
    this.separator = metadata.chunk_key_encoding?.configuration?.separator ?? '/';
    this.prefix = metadata.chunk_key_encoding?.name === 'v2' ? [] : ['c'];
    this.codecs = checkedCodecs(metadata.codecs ?? [], where);
  }

  /**
   * The values of the chunk at `indices` (its whole chunk shape, C order), decoded. A chunk not
   * there is the fill value, unless `required` (one its writer always writes): then an error.
   */
  async chunk(indices, { required = false } = {}) {
    const key = [...this.prefix, ...indices].join(this.separator);
    let bytes = await this.read(`${this.folder}/${key}`);
    const count = this.chunks.reduce((a, b) => a * b, 1);
    if (!bytes && required)
      throw new Error(
        `${this.folder}/${key} is missing (the store is incomplete: copy it again, or convert again)`,
      );
    if (!bytes) return new this.Type(count).fill(this.fill);
    const size = this.Type.BYTES_PER_ELEMENT;
    if (this.codecs.compressors.length)
      bytes = await decodeInPage(
        bytes,
        this.codecs.compressors,
        count * size,
        `${this.folder}/${key}`,
      );
    if (bytes.length !== count * size)
      throw new Error(
        `${this.folder}/${key}: ${bytes.length} bytes where its chunk holds ${count * size}`,
      );
    const aligned = bytes.byteOffset % size === 0 ? bytes : bytes.slice();
    const values = new this.Type(aligned.buffer, aligned.byteOffset, count);
    if (this.codecs.bigEndian && size > 1) swapBytes(new Uint8Array(values.buffer), size);
    return values;
  }

  /** Every value of a small array (a coordinate), C order. */
  async all() {
    if (this.shape.length !== 1)
      throw new Error(`${this.folder}: all() reads one-dimensional arrays`);
    if (this.shape[0] > MAX_COORDINATES)
      throw new Error(
        `${this.folder}: ${this.shape[0]} values are more than the ${MAX_COORDINATES} a coordinate may have`,
      );
    const out = new this.Type(this.shape[0]);
    const [n] = this.shape;
    const [c] = this.chunks;
    for (let b = 0; b * c < n; b++)
      out.set((await this.chunk([b])).subarray(0, Math.min(c, n - b * c)), b * c);
    return out;
  }

  /**
   * The values of the last three dimensions at `leading` (the indices before them, e.g. [t]),
   * whole, C order (x fastest): chunks read `concurrency` at a time.
   */
  async volume(leading = [], { concurrency = 6 } = {}) {
    const inner = this.shape.slice(leading.length);
    if (inner.length !== 3)
      throw new Error(`${this.folder}: not a volume after ${leading.length} indices`);
    const [nz, ny, nx] = inner;
    const [cz, cy, cx] = this.chunks.slice(leading.length);
    if (nz * ny * nx > MAX_VOLUME_VOXELS)
      throw new Error(
        `${this.folder}: a volume of ${nx} × ${ny} × ${nz} is too large to read whole in a page; convert it (npm run convert -- --format zarr) for its levels of detail`,
      );
    const out = new this.Type(nz * ny * nx);
    const at = leading.map((index, n) => Math.floor(index / this.chunks[n]));
    const within = leading.map((index, n) => index % this.chunks[n]);
    const jobs = [];
    for (let bz = 0; bz * cz < nz; bz++)
      for (let by = 0; by * cy < ny; by++)
        for (let bx = 0; bx * cx < nx; bx++) jobs.push([bz, by, bx]);
    const one = async ([bz, by, bx]) => {
      const values = await this.chunk([...at, bz, by, bx]);
      // the chunk's offset of the leading indices within it
      const base = within.reduce((sum, index, n) => sum * this.chunks[n] + index, 0) * cz * cy * cx;
      for (let z = 0; z < cz && bz * cz + z < nz; z++)
        for (let y = 0; y < cy && by * cy + y < ny; y++) {
          const from = base + (z * cy + y) * cx;
          const length = Math.min(cx, nx - bx * cx);
          out.set(
            values.subarray(from, from + length),
            ((bz * cz + z) * ny + by * cy + y) * nx + bx * cx,
          );
        }
    };
    for (let n = 0; n < jobs.length; n += concurrency)
      await Promise.all(jobs.slice(n, n + concurrency).map(one));
    return out;
  }
}

/** The array's shape: whole numbers, at most 2^53 each. */
function checkedShape(shape, where) {
  if (!Array.isArray(shape) || !shape.every((n) => Number.isSafeInteger(n) && n >= 0))
    throw new Error(`${where}: shape ${JSON.stringify(shape)} is not a list of whole numbers`);
  return shape;
}

/**
 * The chunk shape: one positive whole number per dimension of the array, a chunk of at most
 * MAX_CHUNK_BYTES decoded, checked before any chunk is allocated (a few bytes of zarr.json could
 * otherwise claim gigabytes for a small array).
 */
function checkedChunks(chunks, { shape, Type }, where) {
  if (
    !Array.isArray(chunks) ||
    chunks.length !== shape.length ||
    !chunks.every((n) => Number.isSafeInteger(n) && n > 0)
  )
    throw new Error(
      `${where}: chunk_shape ${JSON.stringify(chunks)} is not one positive whole number for each of the ${shape.length} dimensions of the shape`,
    );
  const count = chunks.reduce((a, b) => a * b, 1);
  checkDecodedSize(
    `${where}: a chunk of ${chunks.join(' × ')}`,
    count,
    Type.BYTES_PER_ELEMENT,
    MAX_CHUNK_BYTES,
  );
  return chunks;
}

/** The codecs this reader applies, or an error naming the one it cannot. */
function checkedCodecs(codecs, where) {
  const compressors = COMPRESSORS;
  const unknown = codecs.find(
    (codec) => codec.name !== 'bytes' && !compressors.includes(codec.name),
  );
  if (unknown)
    throw new Error(
      `${where}: codec "${unknown.name}" is not read (Canyon reads bytes, gzip, zlib, zstd and blosc)`,
    );
  const bytes = codecs.find((codec) => codec.name === 'bytes');
  return {
    // bytes to bytes, applied in reverse when reading
    compressors: codecs.filter((codec) => compressors.includes(codec.name)).reverse(),
    bigEndian: bytes?.configuration?.endian === 'big',
  };
}

/** The fill value as a number of the array's type ("NaN" and the infinities as JSON spells them). */
function fillValue(value, Type, where) {
  if (
    value !== null &&
    value !== undefined &&
    !['number', 'string', 'boolean'].includes(typeof value)
  )
    throw new Error(`${where}: fill_value ${JSON.stringify(value)} is not a number`);
  const number =
    value === 'NaN'
      ? NaN
      : value === 'Infinity'
        ? Infinity
        : value === '-Infinity'
          ? -Infinity
          : Number(value ?? 0);
  if (Type === BigInt64Array || Type === BigUint64Array)
    return BigInt(Number.isFinite(number) ? Math.trunc(number) : 0);
  if (Type === Float32Array || Type === Float64Array) return number;
  return Number.isFinite(number) ? number : 0;
}

function swapBytes(bytes, size) {
  for (let n = 0; n < bytes.length; n += size)
    for (let a = 0, b = size - 1; a < b; a++, b--)
      [bytes[n + a], bytes[n + b]] = [bytes[n + b], bytes[n + a]];
}
