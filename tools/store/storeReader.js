// Reads a uint8 array of the store whole (its zarr.json and chunks, missing chunks as the fill
// value), in C order: for the tests and for checking a store by hand; never for large arrays.
import fs from 'node:fs';
import path from 'node:path';
import { decodeChunk } from './brickChunks.js';
import { ZARR_JSON, chunkKey } from './zarrJson.js';

/** @returns {{ metadata: object, shape: number[], codes: Uint8Array }} */
export function readStoreArray(folder) {
  const metadata = JSON.parse(fs.readFileSync(path.join(folder, ZARR_JSON), 'utf8'));
  const { shape } = metadata;
  const chunks = metadata.chunk_grid.configuration.chunk_shape;
  const codes = new Uint8Array(shape.reduce((a, b) => a * b, 1)).fill(metadata.fill_value);
  const grid = shape.map((n, axis) => Math.ceil(n / chunks[axis]));
  const strides = shape.map((_, axis) => shape.slice(axis + 1).reduce((a, b) => a * b, 1));
  const chunkStrides = chunks.map((_, axis) => chunks.slice(axis + 1).reduce((a, b) => a * b, 1));
  for (const indices of allIndices(grid)) {
    const file = path.join(folder, ...chunkKey(indices).split('/'));
    if (!fs.existsSync(file)) continue;
    const chunk = decodeChunk(fs.readFileSync(file));
    // every element of the chunk that lies inside the array
    for (const local of allIndices(chunks)) {
      const at = local.map((l, axis) => indices[axis] * chunks[axis] + l);
      if (at.some((a, axis) => a >= shape[axis])) continue;
      let to = 0;
      let from = 0;
      for (let axis = 0; axis < shape.length; axis++) {
        to += at[axis] * strides[axis];
        from += local[axis] * chunkStrides[axis];
      }
      codes[to] = chunk[from];
    }
  }
  return { metadata, shape, codes };
}

function* allIndices(counts) {
  const index = counts.map(() => 0);
  if (counts.some((n) => n === 0)) return;
  for (;;) {
    yield [...index];
    let axis = counts.length - 1;
    while (axis >= 0 && ++index[axis] === counts[axis]) index[axis--] = 0;
    if (axis < 0) return;
  }
}
