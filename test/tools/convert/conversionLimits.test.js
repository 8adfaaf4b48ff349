// The converter checks what a header or a dataset.json claims before it reads, allocates or
// loops: a NetCDF-4 or NetCDF-3 header declaring a grid beyond the contract's limits, frames that
// cannot fit on the disk of --out, and a damaged dataset.json in --out claiming billions of
// bricks are refused at once, with a message that says what to do, and nothing is written.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { convertOk, runTool } from '../../helpers/runTool.js';
import { netcdf3Layout, encodeValues } from '../../helpers/netcdf3Writer.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { convertDataset } from '../../../tools/convert/convertDataset.js';
import {
  MAX_DATASET_FILES,
  checkDatasetClaims,
  datasetFileCount,
} from '../../../tools/convert/conversionLimits.js';
import { datasetFiles } from '../../../src/shared/dataset/contract.js';

const folder = temporaryFolder();
const convert = (...args) => runTool('tools/convert.js', ['--quiet', ...args], { timeout: 30000 });

/**
 * A NetCDF-4 file of a few KB declaring (time, z, y, x) = `shape`: coordinates on each axis and a
 * float variable in small gzip chunks of which none is written.
 */
async function hugeNetcdf4(name, shape) {
  const { default: h5wasm } = await import('h5wasm/node');
  await h5wasm.ready;
  const file = path.join(folder, name);
  const h5 = new h5wasm.File(file, 'w');
  const axes = ['time', 'z', 'y', 'x'];
  axes.forEach((axis, n) => {
    const data = new Float64Array(shape[n]).map((_, i) => 2 * i + 1);
    const coordinate = h5.create_dataset({ name: axis, data });
    coordinate.create_attribute('units', axis === 'time' ? 'seconds since 2020-01-01' : 'm');
    coordinate.create_attribute('axis', axis === 'time' ? 'T' : axis.toUpperCase());
    coordinate.make_scale(axis);
  });
  const theta = h5.create_dataset({
    name: 'theta',
    data: new Float32Array(0),
    shape: [0, ...shape.slice(1)],
    maxshape: [null, ...shape.slice(1)],
    chunks: [1, 10, 100, 100],
    compression: 'gzip',
    compression_opts: 1,
  });
  theta.resize(shape);
  axes.forEach((axis, n) => theta.attach_scale(n, axis));
  h5.close();
  return file;
}

/** A sparse NetCDF-3 (CDF-5) file declaring theta(z, y, x) = `shape`, its data all holes. */
function hugeNetcdf3(name, [nz, ny, nx]) {
  const file = path.join(folder, name);
  const spec = {
    version: 5,
    dimensions: { z: nz, y: ny, x: nx },
    variables: [
      ...['z', 'y', 'x'].map((axis) => ({
        name: axis,
        dimensions: [axis],
        type: 'double',
        attributes: { units: 'm', axis: axis.toUpperCase() },
      })),
      { name: 'theta', dimensions: ['z', 'y', 'x'], type: 'float' },
    ],
  };
  const layout = netcdf3Layout(spec);
  const fd = fs.openSync(file, 'w');
  fs.writeSync(fd, layout.header, 0, layout.header.length, 0);
  for (const [n, axis] of ['z', 'y', 'x'].entries()) {
    const values = encodeValues(
      'double',
      Array.from({ length: spec.dimensions[axis] }, (_, i) => i),
    );
    fs.writeSync(fd, values, 0, values.length, layout.variables[n].begin);
  }
  fs.ftruncateSync(fd, layout.end);
  fs.closeSync(fd);
  return file;
}

/** Runs `work`, returning its error and the seconds it took. */
async function timed(work) {
  const started = performance.now();
  const error = await work().then(
    () => null,
    (caught) => caught,
  );
  return { error, seconds: (performance.now() - started) / 1000 };
}

test('a NetCDF-4 header declaring 3×1000×2000×2000 is refused in under a second, before any frame', async () => {
  const file = await hugeNetcdf4('huge.nc', [3, 1000, 2000, 2000]);
  assert.ok(fs.statSync(file).size < 200000);
  const out = path.join(folder, 'huge-out');
  const before = fs.readdirSync(folder).sort();
  const { error, seconds } = await timed(() =>
    convertDataset({ out, variables: [{ name: 'theta', source: `${file}:theta` }] }),
  );
  assert.equal(error?.name, 'InputError', error?.stack);
  assert.ok(seconds < 1, `refused after ${seconds.toFixed(2)} s`);
  const message = error.message;
  assert.match(
    message,
    new RegExp(`^${file}: variable "theta" \\(time 3, z 1000, y 2000, x 2000\\)`),
  );
  assert.match(message, /declares a grid of 2000×2000×1000 points/);
  assert.match(message, /more than the 2147483648 \(2\^31\) a Canyon dataset holds/);
  assert.match(message, /crop or subsample it first .*; no frame was read$/);
  // the command line says the same, and leaves nothing beside --out
  const { code, stderr } = convert('--out', out, '--var', `theta=${file}:theta`);
  assert.equal(code, 1);
  assert.equal(stderr, `error: ${message}\n`);
  assert.deepEqual(fs.readdirSync(folder).sort(), before);
});

test('a sparse NetCDF-3 file declaring 2000×2000×1000 cells is refused from its header', () => {
  const file = hugeNetcdf3('huge3.nc', [1000, 2000, 2000]);
  const before = fs.readdirSync(folder).sort();
  const { code, stderr } = convert(
    '--out',
    path.join(folder, 'huge3-out'),
    '--var',
    `t=${file}:theta`,
  );
  assert.equal(code, 1);
  assert.match(
    stderr,
    /huge3\.nc: variable "theta" \(z 1000, y 2000, x 2000\) declares a grid of 2000×2000×1000 points/,
  );
  assert.match(stderr, /at least 3992004999 cells, more than the 2147483648/);
  assert.deepEqual(fs.readdirSync(folder).sort(), before);
});

test('frames that cannot fit on the disk of --out are refused before any is read', async (t) => {
  // 10000 frames of 1000³ cells: 40 TB as float32
  const needed = 10000 * 1000 ** 3 * 4;
  const stats = fs.statfsSync(folder);
  if (Number(stats.bavail) * Number(stats.bsize) >= needed)
    return t.skip('this disk has 40 TB free');
  const file = await hugeNetcdf4('long.nc', [10000, 1000, 1000, 1000]);
  const out = path.join(folder, 'long-out');
  const before = fs.readdirSync(folder).sort();
  const { error, seconds } = await timed(() =>
    convertDataset({ out, variables: [{ name: 'theta', source: `${file}:theta` }] }),
  );
  assert.equal(error?.name, 'InputError', error?.stack);
  assert.ok(seconds < 1, `refused after ${seconds.toFixed(2)} s`);
  assert.match(
    error.message,
    // (θ and its level anomaly, derived by default, both spilled)
    /^--out .*long-out: the conversion needs at least 80000\.0 GB of disk for 2 × 10000 frame\(s\) of 1000×1000×1000 cells .*, and .* has [\d.]+ GB free; free space/,
  );
  assert.deepEqual(fs.readdirSync(folder).sort(), before);
});

// a dataset of 4×3×2 cells in the store, converted as a user would, to damage in --out
const dumps = path.join(folder, 'dumps');
fs.mkdirSync(dumps);
writeEulagDump(path.join(dumps, 'T_0.txt'), new Float32Array(24).fill(300.5), {
  dimensions: [4, 3, 2],
  spacing: [1, 1, 1],
});
const store = convertOk(
  path.join(folder, 'store'),
  '--format',
  'zarr',
  '--var',
  `temperature=${dumps}/T_*.txt`,
);

const damaged = {
  // a few hundred bytes of a damaged file: 10^53 cells in bricks of one
  'grid 10^53': {
    format: 'canyon-dataset',
    version: 1,
    grid: { dimensions: [1e53, 1, 1], spacing: [1, 1, 1], origin: [0, 0, 0] },
    times: [0],
    variables: { t: { kind: 'scalar', arrays: ['s/0/t'], minmax: ['s/0/m'] } },
    store: { path: 's', format: 'zarr-v3', brick: [1, 1, 1], levels: 1 },
  },
  // valid as far as the contract goes: 2048×1024×1024 in bricks of one, 2^31 files
  '2048×1024×1024 in bricks of one': (() => {
    const dataset = structuredClone(store);
    dataset.grid.dimensions = [2048, 1024, 1024];
    dataset.store.brick = [1, 1, 1];
    delete dataset.atlas;
    delete dataset.variables.temperature.frames;
    return dataset;
  })(),
};

for (const [name, dataset] of Object.entries(damaged)) {
  test(`re-converting over a dataset.json claiming ${name} is refused in under a second`, async () => {
    const out = path.join(folder, `damaged-${Object.keys(damaged).indexOf(name)}`);
    fs.mkdirSync(out);
    fs.writeFileSync(path.join(out, 'dataset.json'), JSON.stringify(dataset));
    const before = fs.readdirSync(folder).sort();
    const { error, seconds } = await timed(() =>
      convertDataset({ out, variables: [{ name: 't', source: `${dumps}/T_*.txt` }] }),
    );
    assert.equal(error?.name, 'InputError', error?.stack);
    assert.ok(seconds < 1, `refused after ${seconds.toFixed(2)} s`);
    assert.match(
      error.message,
      /dataset\.json claims .*; it is damaged or was not written by Canyon: mend or remove it, or choose another folder \(nothing was changed\)$/,
    );
    const { code, stderr } = convert('--out', out, '--var', `temperature=${dumps}/T_*.txt`);
    assert.equal(code, 1, stderr);
    assert.match(stderr, /^error: .*dataset\.json claims /);
    assert.deepEqual(fs.readdirSync(folder).sort(), before);
    assert.deepEqual(fs.readdirSync(out), ['dataset.json']);
  });
}

test('the files a dataset names are counted as the contract lists them, without listing them', () => {
  const dataset = structuredClone(store);
  dataset.grid.dimensions = [300, 200, 70];
  dataset.store.levels = 3;
  dataset.times = [0, 1, 2];
  const variable = dataset.variables.temperature;
  variable.frames = ['temperature/000.png', 'temperature/001.png', 'temperature/002.png'];
  variable.arrays = [0, 1, 2].map((level) => `store.zarr/${level}/temperature`);
  variable.minmax = variable.arrays.map((array) => `${array}_minmax`);
  dataset.variables.wind = { ...structuredClone(variable), kind: 'vector' };
  dataset.buildings = 'buildings.x3d';
  dataset.streamlines = ['streamlines/000.x3d'];
  assert.equal(datasetFileCount(dataset), datasetFiles(dataset).length);
  assert.equal(datasetFileCount(store), datasetFiles(store).length);
  assert.doesNotThrow(() => checkDatasetClaims(dataset, 'dataset.json'));
  // the bound: 2^22 files
  assert.equal(MAX_DATASET_FILES, 4194304);
  assert.equal(
    datasetFileCount({ ...dataset, store: { ...dataset.store, levels: 1e9 } }),
    Infinity,
  );
  assert.equal(datasetFileCount({ ...dataset, times: { length: 1e15 } }) > MAX_DATASET_FILES, true);
  // a store whose loops would run over nothing for ever: refused before counting
  const endless = structuredClone(store);
  endless.grid.dimensions = [1, 0, 1];
  endless.store.brick = [1e-320, 1, 1];
  assert.throws(() => checkDatasetClaims(endless, 'dataset.json'), /not three whole numbers/);
});
