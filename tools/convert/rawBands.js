// Walking spilled frames (raw float32 files in voxel order, NaN missing) a band of voxels at a
// time, several of them in step, and writing a derived frame band by band as it comes: what the
// derived scalars (a level anomaly, a change from a frame) are computed in, so that a worker
// holds a band of each file, never a frame, whatever the grid.
import fs from 'node:fs';
import { BAND_VOXELS, readFully } from './atlasEncoder.js';

/**
 * Calls `visit(bands, length, first)` for each band of `rawFiles` (as many voxels of each, from
 * voxel `first`; the arrays are reused from band to band), in order. When `output` is given,
 * the Float32Array `visit` returns (its first `length` values) is written there at `first`.
 * @param {string[]} rawFiles frames of the same grid (refused when their sizes differ)
 * @param {{ output?: string|null, bandVoxels?: number }} options
 * @param {(bands: Float32Array[], length: number, first: number) => Float32Array|void} visit
 * @returns {number} the voxels of a frame
 */
export function eachRawBand(rawFiles, { output = null, bandVoxels = BAND_VOXELS }, visit) {
  const fds = rawFiles.map((file) => fs.openSync(file, 'r'));
  let out = null;
  try {
    const sizes = fds.map((fd) => fs.fstatSync(fd).size);
    if (sizes.some((size) => size !== sizes[0]))
      throw new Error(`${rawFiles.join(', ')}: raw frames of ${sizes.join(', ')} bytes differ`);
    const count = sizes[0] / 4;
    out = output === null ? null : fs.openSync(output, 'w');
    const bands = fds.map(() => new Float32Array(Math.max(1, Math.min(bandVoxels, count))));
    for (let first = 0; first < count; first += bands[0].length) {
      const length = Math.min(bands[0].length, count - first);
      fds.forEach((fd, n) =>
        readFully(fd, new Uint8Array(bands[n].buffer), 0, 4 * length, 4 * first),
      );
      const written = visit(bands, length, first);
      if (out !== null) writeBand(out, written, length, first);
    }
    return count;
  } finally {
    for (const fd of fds) fs.closeSync(fd);
    if (out !== null) fs.closeSync(out);
  }
}

function writeBand(fd, band, length, first) {
  const bytes = new Uint8Array(band.buffer, band.byteOffset, 4 * length);
  for (let done = 0; done < bytes.length;)
    done += fs.writeSync(fd, bytes, done, bytes.length - done, 4 * first + done);
}

/** A band's summary: { min, max, missing } of its first `length` values, added to `summary`. */
export function summarise(values, length, summary) {
  for (let n = 0; n < length; n++) {
    const value = values[n];
    if (value !== value) summary.missing++;
    else {
      if (value < summary.min) summary.min = value;
      if (value > summary.max) summary.max = value;
    }
  }
  return summary;
}
