// Worker thread of the converter. "read": parse one frame of one variable and spill its values
// (float32, voxel order) to a raw file; non-finite values become missing there, whatever the
// format, and are counted in a warning. "encode": turn the raw files of one frame into codes,
// pack the atlas and write its PNG. Buffers are kept from task to task, so a worker's memory
// stays flat however many frames it converts.
import fs from 'node:fs';
import { parentPort } from 'node:worker_threads';
import { readFrame } from './sources.js';
import {
  encodeScalarField,
  encodeVectorField,
  finiteSummary,
} from '../../src/shared/valueEncoding.js';
import { packAtlas } from '../../src/shared/atlasLayout.js';
import { writePng } from './pngFile.js';
import { collectGarbage } from './collectGarbage.js';

const reused = new Map();
/** A typed array of `length` kept under `key` for the next task that needs the same. */
function scratch(key, Type, length) {
  let array = reused.get(key);
  if (array?.length !== length) {
    array = new Type(length);
    reused.set(key, array);
  }
  return array;
}

async function read({ frame, options, rawFile }) {
  const { values, ...summary } = await readFrame(frame, options);
  // the range is taken from the values as spilled: a double beyond ±3.4e38 is Infinity there
  const counts = finiteSummary(values);
  fs.writeFileSync(rawFile, values);
  const warnings =
    counts.nonFinite > 0
      ? [
          `warning: ${options.name}: ${frameLabel(frame)}: ${counts.nonFinite} value(s) not finite ` +
            '(Inf, or beyond the float32 range ±3.4e38) are taken as missing; write -1e34 for missing values',
        ]
      : [];
  return { result: { ...summary, ...counts }, warnings };
}

function frameLabel(frame) {
  if (frame.kind === 'eulag') return frame.file;
  if (frame.kind === 'slices') return frame.files[0];
  return `${frame.description.file}:${frame.description.variable} time step ${frame.t}`;
}

function readRaw(file, slot) {
  const fd = fs.openSync(file, 'r');
  try {
    const values = scratch(`raw${slot}`, Float32Array, fs.fstatSync(fd).size / 4);
    fs.readSync(fd, values, 0, values.byteLength, 0);
    return values;
  } finally {
    fs.closeSync(fd);
  }
}

function encode({ rawFiles, kind, range, layout, pngFile, variable }) {
  const channels = kind === 'vector' ? 3 : 1;
  const fields = rawFiles.map(readRaw);
  const codes = scratch(`codes${channels}`, Uint8Array, fields[0].length * channels);
  const encoded =
    kind === 'vector'
      ? encodeVectorField(fields, range, codes)
      : encodeScalarField(fields[0], range, codes);
  // slices fill whole tiles, so only tiles past the last slice keep the zeros of a new image
  const image = packAtlas(
    codes,
    layout,
    channels,
    scratch(`image${channels}`, Uint8Array, layout.width * layout.height * channels),
  );
  // the layout travels in the PNG too, for markup that names only the image (Figure 2)
  const bytes = writePng(pngFile, image, layout.width, layout.height, channels, {
    'canyon:atlas': JSON.stringify(layout),
    'canyon:variable': JSON.stringify(variable),
  });
  return { below: encoded.below, above: encoded.above, missing: encoded.missing, bytes };
}

parentPort.on('message', async (task) => {
  try {
    const { result, warnings } =
      task.type === 'read' ? await read(task) : { result: encode(task), warnings: [] };
    // a frame's PNG buffers would otherwise linger: collecting keeps the worker's peak flat
    if (task.type === 'encode') collectGarbage();
    parentPort.postMessage({ result, warnings });
  } catch (error) {
    parentPort.postMessage({
      error: { message: error.message, name: error.name, stack: error.stack },
    });
  }
});
