// The scale benchmark's per-frame work (tools/bench/scaleBench.js), run in its worker threads
// (scaleWorker.js) or in-process (the tests): "zarr" writes one frame of the procedural field
// (scaleField.js) into the store with the converter's own pyramid writer, its level-0 runs
// computed instead of read from a spilled frame; "png" spills the frame to a raw float32 file a
// few layers at a time, encodes its atlas PNG with the converter's encoder and deletes the file
// (the PNG path only exists while the atlas fits, so a raw frame is at most a few hundred MB).
import fs from 'node:fs';
import { writeFramePyramid } from '../store/pyramidWriter.js';
import { encodeAtlasPng } from '../convert/atlasEncoder.js';
import { SCALE_RANGE, scaleLayers, scaleLevelZero } from './scaleField.js';

/** About how many voxels of a raw frame are computed and written at a time. */
const LAYER_VOXELS = 2 ** 22;

/** One frame into the store: { bricks, bytes, below, above } (pyramidWriter.js). */
export function writeScaleFrame({ dimensions, t, brick, gzip, arrays, minmax }) {
  return writeFramePyramid({
    kind: 'scalar',
    range: SCALE_RANGE,
    t,
    dimensions,
    brick,
    gzip,
    arrays,
    minmax,
    levelZero: scaleLevelZero(dimensions, t, brick),
  });
}

/** One frame's atlas PNG by way of a raw file `rawFile`, deleted after: the encoder's counts. */
export async function writeScalePng({ dimensions, t, layout, pngFile, rawFile, variable }) {
  const [nx, ny, nz] = dimensions;
  const step = Math.max(1, Math.floor(LAYER_VOXELS / (nx * ny)));
  const layers = new Float32Array(step * nx * ny);
  const fd = fs.openSync(rawFile, 'w');
  try {
    for (let k0 = 0; k0 < nz; k0 += step) {
      const k1 = Math.min(nz, k0 + step);
      const values = scaleLayers(dimensions, t, k0, k1, layers).subarray(0, (k1 - k0) * nx * ny);
      const bytes = new Uint8Array(values.buffer, 0, values.byteLength);
      for (let done = 0; done < bytes.length;)
        done += fs.writeSync(fd, bytes, done, bytes.length - done);
    }
  } finally {
    fs.closeSync(fd);
  }
  try {
    // the layout and variable travel in the PNG too, as the converter's do (convertWorker.js)
    const text = {
      'canyon:atlas': JSON.stringify(layout),
      'canyon:variable': JSON.stringify(variable),
    };
    return await encodeAtlasPng({
      rawFiles: [rawFile],
      kind: 'scalar',
      range: SCALE_RANGE,
      layout,
      pngFile,
      text,
    });
  } finally {
    fs.rmSync(rawFile, { force: true });
  }
}

export const SCALE_TASKS = {
  zarr: writeScaleFrame,
  png: writeScalePng,
};
