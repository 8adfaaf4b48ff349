// Reads Zarr v3 arrays over HTTP (or any fetch), as Canyon's converter writes them and as
// zarr-python and xarray do: regular chunk grids, the default chunk key encoding, the bytes codec
// (either byte order) with gzip (inflated by the platform's DecompressionStream) or no
// compression; uint8, int/uint 16 and 32, float32 and float64 values. A chunk that is not there
// is the fill value, as the specification says. Shared by the renderer (frames on the GPU) and
// the viewer's tools (a frame's codes).

const TYPES = {
  uint8: Uint8Array,
  int8: Int8Array,
  uint16: Uint16Array,
  int16: Int16Array,
  uint32: Uint32Array,
  int32: Int32Array,
  float32: Float32Array,
  float64: Float64Array,
};

/** The bytes at a URL, or null where there are none (404: a chunk never written). */
async function fetchBytes(url) {
  const response = await fetch(url);
  if (response.status === 404) return null;
  if (!response.ok) throw new Error(`cannot read ${url} (HTTP ${response.status})`);
  return new Uint8Array(await response.arrayBuffer());
}

async function gunzip(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/**
 * Opens the array whose folder is at `url` (ending without '/'): its zarr.json read and checked.
 * @returns {Promise<ZarrArray>}
 */
export async function openZarrArray(url, { read = fetchBytes } = {}) {
  const folder = url.replace(/\/+$/, '');
  const bytes = await read(`${folder}/zarr.json`);
  if (!bytes) throw new Error(`${folder}: no zarr.json (not a Zarr v3 array)`);
  let metadata;
  try {
    metadata = JSON.parse(new TextDecoder().decode(bytes));
  } catch {
    throw new Error(`${folder}/zarr.json is not JSON`);
  }
  return new ZarrArray(folder, metadata, read);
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
    this.shape = metadata.shape;
    this.chunks = metadata.chunk_grid.configuration.chunk_shape;
    this.fill = Number(metadata.fill_value ?? 0) || 0;
    this.dimensions = metadata.dimension_names ?? null;
    this.attributes = metadata.attributes ?? {};
    this.separator = metadata.chunk_key_encoding?.configuration?.separator ?? '/';
    this.prefix = metadata.chunk_key_encoding?.name === 'v2' ? [] : ['c'];
    this.codecs = checkedCodecs(metadata.codecs ?? [], where);
  }

  /** The values of the chunk at `indices` (its whole chunk shape, C order), decoded. */
  async chunk(indices) {
    const key = [...this.prefix, ...indices].join(this.separator);
    let bytes = await this.read(`${this.folder}/${key}`);
    const count = this.chunks.reduce((a, b) => a * b, 1);
    if (!bytes) return new this.Type(count).fill(this.fill);
    if (this.codecs.gzip) bytes = await gunzip(bytes);
    const size = this.Type.BYTES_PER_ELEMENT;
    if (bytes.length !== count * size)
      throw new Error(
        `${this.folder}/${key}: ${bytes.length} bytes where its chunk holds ${count * size}`,
      );
    const aligned = bytes.byteOffset % size === 0 ? bytes : bytes.slice();
    const values = new this.Type(aligned.buffer, aligned.byteOffset, count);
    if (this.codecs.bigEndian && size > 1) swapBytes(new Uint8Array(values.buffer), size);
    return values;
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

/** The codecs this reader applies, or an error naming the one it cannot. */
function checkedCodecs(codecs, where) {
  const names = codecs.map((codec) => codec.name);
  const known = ['bytes', 'gzip'];
  const unknown = names.find((name) => !known.includes(name));
  if (unknown)
    throw new Error(
      `${where}: codec "${unknown}" is not read (Canyon reads bytes and gzip); write the store with gzip`,
    );
  const bytes = codecs.find((codec) => codec.name === 'bytes');
  return { gzip: names.includes('gzip'), bigEndian: bytes?.configuration?.endian === 'big' };
}

function swapBytes(bytes, size) {
  for (let n = 0; n < bytes.length; n += size)
    for (let a = 0, b = size - 1; a < b; a++, b--)
      [bytes[n + a], bytes[n + b]] = [bytes[n + b], bytes[n + a]];
}
