// Worker thread of the converter. "read": parse one frame of one variable and spill its values
// (float32, voxel order) to a raw file, in bands of levels where the format reads so
// (readFrameBands, tools/formats/index.js), else whole; non-finite values become missing there,
// whatever the format, and are counted in a warning. "encode": turn the raw files of one frame
// into codes and its atlas PNG a band of image rows at a time (atlasEncoder.js), so a worker
// holds a band, not a frame. "speed": the wind's speed from its components' raw files into a raw
// file of its own, a band at a time (derivedSpeed.js), encoded afterwards as any scalar; so are
// "anomaly", a scalar's level anomaly (derivedAnomaly.js), and "change", its change from a frame
// (derivedChange.js). "zarr":
// one frame's codes at every level of detail into the Zarr store, a run of bricks at a time
// (zarr/pyramidWriter.js). "values": one frame of a scalar's exact float32 values into the values
// store, in chunks of whole columns (store/valuesWriter.js).
import fs from 'node:fs';
import { parentPort } from 'node:worker_threads';
import { formatNamed, frameLabel } from '../formats/index.js';
import { finiteSummary } from '../../src/shared/valueEncoding.js';
import { encodeAtlasPng } from './atlasEncoder.js';
import { writeSpeedFrame } from './derivedSpeed.js';
import { writeAnomalyFrame } from './derivedAnomaly.js';
import { writeChangeFrame } from './derivedChange.js';
import { collectGarbage } from '../support/collectGarbage.js';
import { writeFramePyramid } from '../store/pyramidWriter.js';
import { writeFrameValues } from '../store/valuesWriter.js';

/** Bytes spilled between two collections of the read buffers left behind. */
const GARBAGE_BYTES = 16 * 2 ** 20;

async function read({ frame, options, rawFile }) {
  const format = formatNamed(frame.kind);
  const counts = { min: Infinity, max: -Infinity, missing: 0, nonFinite: 0 };
  const fd = fs.openSync(rawFile, 'w');
  let summary;
  try {
    let position = 0;
    let collected = 0;
    const spill = (values) => {
      // the range is taken from the values as spilled: a double beyond ±3.4e38 is Infinity there
      const band = finiteSummary(values);
      if (band.min < counts.min) counts.min = band.min;
      if (band.max > counts.max) counts.max = band.max;
      counts.missing += band.missing;
      counts.nonFinite += band.nonFinite;
      const bytes = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
      for (let done = 0; done < bytes.length;)
        done += fs.writeSync(fd, bytes, done, bytes.length - done, position + done);
      position += bytes.length;
      // each band's read leaves buffers that V8 frees lazily: collect every few bands
      if (position - collected >= GARBAGE_BYTES) {
        collectGarbage();
        collected = position;
      }
    };
    if (format.readFrameBands) summary = await format.readFrameBands(frame, options, spill);
    else {
      const { values, ...rest } = await format.readFrame(frame, options);
      spill(values);
      summary = rest;
    }
  } finally {
    fs.closeSync(fd);
  }
  const warnings =
    counts.nonFinite > 0
      ? [
          `warning: ${options.name}: ${frameLabel(frame)}: ${counts.nonFinite} value(s) not finite ` +
            '(Inf, or beyond the float32 range ±3.4e38) are taken as missing; write -1e34 for missing values',
        ]
      : [];
  return { result: { ...summary, ...counts }, warnings };
}

async function encode({ rawFiles, kind, range, layout, pngFile, variable }) {
  // the layout travels in the PNG too, for markup that names only the image (Figure 2)
  const text = {
    'canyon:atlas': JSON.stringify(layout),
    'canyon:variable': JSON.stringify(variable),
  };
  return encodeAtlasPng({ rawFiles, kind, range, layout, pngFile, text });
}

/** Each task type's work: its result, and the warnings to pass on. */
const TASKS = {
  read,
  encode: async (task) => ({ result: await encode(task), warnings: [] }),
  speed: async (task) => ({ result: writeSpeedFrame(task), warnings: [] }),
  anomaly: async (task) => ({ result: writeAnomalyFrame(task), warnings: [] }),
  change: async (task) => ({ result: writeChangeFrame(task), warnings: [] }),
  zarr: async (task) => ({ result: writeFramePyramid(task), warnings: [] }),
  values: async (task) => ({ result: writeFrameValues(task), warnings: [] }),
};

parentPort.on('message', async (task) => {
  try {
    const { result, warnings } = await TASKS[task.type](task);
    // a frame's band buffers would otherwise linger: collecting keeps the worker's peak flat
    collectGarbage();
    parentPort.postMessage({ result, warnings });
  } catch (error) {
    parentPort.postMessage({
      error: { message: error.message, name: error.name, stack: error.stack },
    });
  }
});
