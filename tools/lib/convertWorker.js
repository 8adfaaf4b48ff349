// Worker thread of the converter. "read": parse one frame of one variable and spill its values
// (float32, voxel order) to a raw file. "encode": turn the raw files of one frame into codes,
// pack the atlas and write its PNG.
import fs from 'node:fs';
import { parentPort } from 'node:worker_threads';
import { readFrame } from './sources.js';
import { encodeScalarField, encodeVectorField } from '../../src/shared/valueEncoding.js';
import { packAtlas } from '../../src/shared/atlasLayout.js';
import { writePng } from './pngFile.js';

async function read({ frame, options, rawFile }) {
  const result = await readFrame(frame, options);
  const { values, ...summary } = result;
  fs.writeFileSync(rawFile, new Uint8Array(values.buffer, values.byteOffset, values.byteLength));
  return summary;
}

function readRaw(file) {
  const bytes = fs.readFileSync(file);
  return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
}

function encode({ rawFiles, kind, range, layout, pngFile }) {
  const channels = kind === 'vector' ? 3 : 1;
  const fields = rawFiles.map(readRaw);
  const encoded = kind === 'vector' ? encodeVectorField(fields, range) : encodeScalarField(fields[0], range);
  const image = packAtlas(encoded.codes, layout, channels);
  const bytes = writePng(pngFile, image, layout.width, layout.height, channels);
  return { below: encoded.below, above: encoded.above, missing: encoded.missing, bytes };
}

parentPort.on('message', async (task) => {
  try {
    const result = task.type === 'read' ? await read(task) : encode(task);
    parentPort.postMessage({ result });
  } catch (error) {
    parentPort.postMessage({ error: { message: error.message, name: error.name, stack: error.stack } });
  }
});
