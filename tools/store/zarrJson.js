// The metadata of a Zarr v3 store (https://zarr-specs.readthedocs.io/en/latest/v3/core/): one
// zarr.json per group and per array, and where an array's chunks lie. Only what Canyon writes:
// regular chunk grids, the default chunk key encoding with '/', the bytes codec, then gzip for
// codes and exact values (browsers inflate it with DecompressionStream) or nothing for the small
// coordinates.
import fs from 'node:fs';
import path from 'node:path';

export const ZARR_JSON = 'zarr.json';

/** A group's zarr.json. */
export function groupMetadata(attributes = {}) {
  return { zarr_format: 3, node_type: 'group', attributes };
}

/**
 * An array's zarr.json.
 * @param {object} array
 * @param {number[]} array.shape @param {number[]} array.chunks the chunk shape
 * @param {string[]} array.dimensions the dimension names
 * @param {'uint8' | 'float32' | 'float64'} [array.dataType] @param {number | null} [array.gzip]
 *   the gzip level, null for none @param {object} [array.attributes]
 * @param {number | 'NaN'} [array.fill] the value of a chunk not written (JSON spells NaN "NaN")
 */
export function arrayMetadata({
  shape,
  chunks,
  dimensions,
  dataType = 'uint8',
  gzip = null,
  attributes = {},
  fill = 0,
}) {
  const bytes =
    dataType === 'uint8'
      ? { name: 'bytes' }
      : { name: 'bytes', configuration: { endian: 'little' } };
  return {
    zarr_format: 3,
    node_type: 'array',
    shape,
    data_type: dataType,
    chunk_grid: { name: 'regular', configuration: { chunk_shape: chunks } },
    chunk_key_encoding: { name: 'default', configuration: { separator: '/' } },
    fill_value: fill,
    codecs: gzip === null ? [bytes] : [bytes, { name: 'gzip', configuration: { level: gzip } }],
    attributes,
    dimension_names: dimensions,
  };
}

/** The path of a chunk (its indices along each dimension) inside its array's folder. */
export function chunkKey(indices) {
  return ['c', ...indices].join('/');
}

/** Writes a group's or array's zarr.json into `folder` (made if needed). */
export function writeZarrJson(folder, metadata) {
  fs.mkdirSync(folder, { recursive: true });
  fs.writeFileSync(path.join(folder, ZARR_JSON), `${JSON.stringify(metadata, null, 2)}\n`);
}

/** Writes one chunk's encoded bytes at its key inside the array's folder. */
export function writeChunk(arrayFolder, indices, bytes) {
  const file = path.join(arrayFolder, ...chunkKey(indices).split('/'));
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, bytes);
}
