import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openNetcdf } from '../../../../tools/formats/netcdf/netcdfFile.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { sharedData } from '../../../helpers/sharedData.js';
import { runTool } from '../../../helpers/runTool.js';

const folder = temporaryFolder();
const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');

/** What the file holds at [t, k, j, i]: its own index, so that a misplaced value shows. */
const valueAt = (t, k, j, i) => ((t * 100 + k) * 1000 + j) * 1000 + i;

/** A NetCDF-4 file with one (time, z, y, x) float64 variable of 2 frames larger than a slab. */
async function largeFile(name, options = {}) {
  const { default: h5wasm } = await import('h5wasm/node');
  await h5wasm.ready;
  const shape = [2, 30, 300, 250];
  const file = path.join(folder, name);
  const h5 = new h5wasm.File(file, 'w');
  const dataset = h5.create_dataset({
    name: 'v',
    data: new Float64Array(0),
    shape: [0, ...shape.slice(1)],
    maxshape: [null, ...shape.slice(1)],
    chunks: [1, 7, 300, 250],
    ...options,
  });
  dataset.resize(shape);
  const level = new Float64Array(shape[2] * shape[3]);
  for (let t = 0; t < shape[0]; t++) {
    for (let k = 0; k < shape[1]; k++) {
      for (let j = 0; j < shape[2]; j++)
        for (let i = 0; i < shape[3]; i++) level[j * shape[3] + i] = valueAt(t, k, j, i);
      dataset.write_slice([[t, t + 1], [k, k + 1], [], []], level);
    }
  }
  h5.close();
  return { file, shape };
}

for (const [name, options] of [
  ['plain.nc', {}],
  ['compressed.nc', { compression: 'gzip', compression_opts: 1 }],
]) {
  test(`NetCDF-4 ${name}: a frame larger than a slab is read in slabs, in order`, async () => {
    const { file, shape } = await largeFile(name, options);
    const { default: h5wasm } = await import('h5wasm/node');
    const module = await h5wasm.ready;
    const nc = await openNetcdf(file);
    try {
      const heapBefore = module.HEAPU8.length;
      const frame = nc.read('v', { 0: 1 });
      assert.equal(frame.length, shape[1] * shape[2] * shape[3]);
      let n = 0;
      for (let k = 0; k < shape[1]; k++)
        for (let j = 0; j < shape[2]; j++)
          for (let i = 0; i < shape[3]; i++) {
            if (frame[n] !== valueAt(1, k, j, i))
              assert.fail(`[1, ${k}, ${j}, ${i}]: ${frame[n]}, not ${valueAt(1, k, j, i)}`);
            n++;
          }
      // the frame (18 MB) did not pass through the WebAssembly heap whole
      assert.ok(module.HEAPU8.length - heapBefore < frame.byteLength, 'heap grew by a frame');
      const row = nc.read('v', { 0: 0, 1: 29, 2: 7 });
      assert.deepEqual(
        Array.from(row),
        Array.from({ length: shape[3] }, (_, i) => valueAt(0, 29, 7, i)),
      );
      const column = nc.read('v', { 0: 1, 2: 299, 3: 249 });
      assert.deepEqual(
        Array.from(column),
        Array.from({ length: shape[1] }, (_, k) => valueAt(1, k, 299, 249)),
      );
    } finally {
      nc.close();
    }
  });
}

test(
  'PALM NetCDF-4: each frame read by hyperslab is that frame of the whole',
  { skip: palm.skip },
  async () => {
    const nc = await openNetcdf(palm.file);
    try {
      const theta = nc.variables.get('theta');
      const whole = nc.read('theta');
      const size = theta.shape.slice(1).reduce((a, b) => a * b);
      for (let t = 0; t < theta.shape[0]; t++)
        assert.deepEqual(nc.read('theta', { 0: t }), whole.subarray(t * size, (t + 1) * size));
    } finally {
      nc.close();
    }
  },
);

test('a truncated NetCDF-4 file: one error line naming the file and the cause, no HDF5 diagnostics', async () => {
  const { file } = await largeFile('whole.nc');
  const cut = path.join(folder, 'cut.nc');
  const bytes = fs.readFileSync(file);
  for (const length of [64, 4096, Math.floor(bytes.length / 2)]) {
    fs.writeFileSync(cut, bytes.subarray(0, length));
    await assert.rejects(openNetcdf(cut), (error) => {
      assert.equal(error.name, 'InputError');
      assert.match(
        error.message,
        new RegExp(`^${cut}: cannot read as NetCDF-4/HDF5 \\(.+\\); .*copy`),
      );
      assert.doesNotMatch(error.message, /\n|HDF5-DIAG/);
      return true;
    });
  }
  const { code, stderr } = runTool('tools/convert.js', [
    '--out',
    path.join(folder, 'out'),
    '--var',
    `v=${cut}:v`,
  ]);
  assert.equal(code, 1);
  assert.equal(stderr.trim().split('\n').length, 1, stderr);
  assert.match(stderr, /^error: .*truncated file: eof = \d+/);
});
