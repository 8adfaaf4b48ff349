// The speed of the wind vector, |v| = sqrt(u² + v² (+ w²)), derived at conversion time from the
// components' float32 values as spilled (not from their 8-bit codes, whose quantisation would
// add up), a band of voxels at a time: each frame's speed is spilled as a raw file of its own
// and then coded and written as any scalar frame, over its own range. A voxel where any
// component is missing is missing.
import fs from 'node:fs';
import { BAND_VOXELS, readFully } from './atlasEncoder.js';

/** The quantity `derivedFrom` names, and the derived variable's name for a vector. */
export const SPEED_QUANTITY = 'speed';
export const speedName = (vector) => `${vector}_${SPEED_QUANTITY}`;

/**
 * Writes the speed of one frame from its components' raw files (two or three, float32 in voxel
 * order, NaN missing) to `rawFile`, and returns its range and count of missing voxels:
 * { min, max, missing } (min > max when every voxel is missing).
 */
export function writeSpeedFrame({ rawFiles, rawFile }, bandVoxels = BAND_VOXELS) {
  const counts = { min: Infinity, max: -Infinity, missing: 0 };
  const fds = rawFiles.map((file) => fs.openSync(file, 'r'));
  const out = fs.openSync(rawFile, 'w');
  try {
    const sizes = fds.map((fd) => fs.fstatSync(fd).size);
    if (sizes.some((size) => size !== sizes[0]))
      throw new Error(`${rawFiles.join(', ')}: raw frames of ${sizes.join(', ')} bytes differ`);
    const count = sizes[0] / 4;
    const components = fds.map(() => new Float32Array(Math.min(bandVoxels, count)));
    const speed = new Float32Array(Math.min(bandVoxels, count));
    const speedBytes = new Uint8Array(speed.buffer);
    for (let first = 0; first < count; first += speed.length) {
      const length = Math.min(speed.length, count - first);
      fds.forEach((fd, c) =>
        readFully(fd, new Uint8Array(components[c].buffer), 0, 4 * length, 4 * first),
      );
      magnitudes(components, length, speed, counts);
      for (let done = 0; done < 4 * length;)
        done += fs.writeSync(out, speedBytes, done, 4 * length - done, 4 * first + done);
    }
  } finally {
    for (const fd of fds) fs.closeSync(fd);
    fs.closeSync(out);
  }
  return counts;
}

/** The first `length` speeds of the bands into `speed` (NaN where a component is), counted. */
function magnitudes([u, v, w], length, speed, counts) {
  for (let n = 0; n < length; n++) {
    const a = u[n];
    const b = v[n];
    const c = w ? w[n] : 0;
    speed[n] = Math.sqrt(a * a + b * b + c * c);
    // the range of the speeds as stored (float32), which the encoder reads back
    const value = speed[n];
    if (value !== value) counts.missing++;
    else {
      if (value < counts.min) counts.min = value;
      if (value > counts.max) counts.max = value;
    }
  }
}
