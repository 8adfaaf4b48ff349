// Writes one frame of one scalar's exact values into the values store (valuesStore.js): the
// spilled float32 frame cut into chunks of whole columns (1, nz, cy, cx), each gzipped and written
// at c/T/0/Y/X. The frame is read a band of rows at a time, and a band across x in segments
// when the grid is wide, so a worker holds a few MB whatever the grid. Every chunk is written
// (a chunk all missing gzips to a few bytes), so a chunk never read is never a stale one.
import fs from 'node:fs';
import { readFully } from '../convert/atlasEncoder.js';
import { encodeChunk } from './brickChunks.js';
import { writeChunk } from './zarrJson.js';

/** About how many values a worker holds of a band (4 bytes each). */
const SEGMENT_VALUES = 2 ** 21;

/**
 * @param {object} task
 * @param {string} task.rawFile the frame's float32 values, i + nx (j + ny k), NaN missing
 * @param {number[]} task.dimensions [nx, ny, nz] @param {number[]} task.chunk [nz, cy, cx]
 * @param {number} task.t the frame @param {string} task.array the array's folder
 * @param {number} task.gzip the gzip level
 * @returns {{ chunks: number, bytes: number }} the chunks written and their size
 */
export function writeFrameValues({ rawFile, dimensions, chunk, t, array, gzip }) {
  const [nx, ny, nz] = dimensions;
  const [, cy, cx] = chunk;
  const fd = fs.openSync(rawFile, 'r');
  const written = { chunks: 0, bytes: 0 };
  try {
    const size = fs.fstatSync(fd).size;
    if (size !== nx * ny * nz * 4)
      throw new Error(`${rawFile}: ${size} bytes, not the ${nx * ny * nz * 4} of its grid`);
    // a segment: whole chunks across x, as many as SEGMENT_VALUES allows (at least one)
    const across = Math.max(1, Math.floor(SEGMENT_VALUES / (nz * cy * cx)));
    const segment = new Float32Array(nz * cy * across * cx);
    const values = new Float32Array(nz * cy * cx);
    for (let by = 0; by * cy < ny; by++)
      for (let bx = 0; bx * cx < nx; bx += across) {
        const width = Math.min(across * cx, nx - bx * cx);
        const rows = Math.min(cy, ny - by * cy);
        readSegment(fd, segment, { nx, ny, nz, cy, rows, j0: by * cy, i0: bx * cx, width });
        for (let b = 0; b < across && (bx + b) * cx < nx; b++) {
          const stride = across * cx;
          cutChunk(segment, values, { nz, cy, cx, rows, stride, i0: b * cx, width });
          const bytes = encodeChunk(new Uint8Array(values.buffer), gzip);
          writeChunk(array, [t, 0, by, bx + b], bytes);
          written.chunks++;
          written.bytes += bytes.length;
        }
      }
  } finally {
    fs.closeSync(fd);
  }
  return written;
}

/**
 * Rows j0 … j0 + rows − 1 of every layer, columns i0 … i0 + width − 1, into `segment` (layer,
 * row, column; rows `stride` = its length / (nz cy) values apart).
 */
function readSegment(fd, segment, { nx, ny, nz, cy, rows, j0, i0, width }) {
  const stride = segment.length / (nz * cy);
  const bytes = new Uint8Array(segment.buffer);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < rows; j++)
      readFully(fd, bytes, (k * cy + j) * stride * 4, width * 4, ((k * ny + j0 + j) * nx + i0) * 4);
}

/**
 * One chunk (z, y, x; x fastest) from the segment's columns i0 … i0 + cx − 1: the voxels past the
 * grid's edge (beyond `width` columns or `rows` rows) are NaN, as Zarr pads an edge chunk.
 */
function cutChunk(segment, values, { nz, cy, cx, rows, stride, i0, width }) {
  values.fill(NaN);
  const columns = Math.min(cx, width - i0);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < rows; j++) {
      const from = (k * cy + j) * stride + i0;
      values.set(segment.subarray(from, from + columns), (k * cy + j) * cx);
    }
}
