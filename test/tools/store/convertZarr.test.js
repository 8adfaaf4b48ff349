import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { convertOk, runTool } from '../../helpers/runTool.js';
import { readFrameCodes } from '../../../tools/io/datasetReader.js';
import { readStoreArray } from '../../../tools/store/storeReader.js';
import { outputFormats } from '../../../tools/store/convertStore.js';
import { storeLevelCount } from '../../../tools/store/storeLayout.js';
import { datasetFiles } from '../../../src/shared/dataset/contract.js';
import { GRID, reduceReference, writeZarrRun } from './zarrRun.js';

const folder = temporaryFolder();
const flags = writeZarrRun(path.join(folder, 'run'));
const out = path.join(folder, 'zarr');
const dataset = convertOk(out, ...flags, '--format', 'zarr');
const [nx, ny, nz] = GRID.dimensions;

test('--format zarr writes the store beside the PNG frames, named in dataset.json', () => {
  assert.deepEqual(dataset.store, {
    path: 'store.zarr',
    format: 'zarr-v3',
    brick: [64, 64, 64],
    levels: 2,
  });
  assert.deepEqual(Object.keys(dataset.variables), ['temperature', 'wind', 'wind_speed']);
  for (const [name, variable] of Object.entries(dataset.variables)) {
    assert.deepEqual(variable.arrays, [`store.zarr/0/${name}`, `store.zarr/1/${name}`]);
    assert.deepEqual(variable.minmax, [
      `store.zarr/0/${name}_minmax`,
      `store.zarr/1/${name}_minmax`,
    ]);
    // the grid's atlas fits: the viewer's PNG frames are there too
    assert.equal(variable.frames.length, 2);
  }
});

test('level 0 holds the codes of the PNG frames, a vector as (t, c, z, y, x)', () => {
  for (const [name, variable] of Object.entries(dataset.variables)) {
    const { shape, codes } = readStoreArray(path.join(out, variable.arrays[0]));
    const vector = variable.kind === 'vector';
    assert.deepEqual(shape, [2, ...(vector ? [3] : []), nz, ny, nx]);
    const voxels = nx * ny * nz;
    for (let t = 0; t < 2; t++) {
      const png = readFrameCodes(out, dataset, name, t);
      const channels = vector ? 3 : 1;
      for (let c = 0; c < channels; c++)
        for (let n = 0; n < voxels; n += 1) {
          const stored = codes[(t * channels + c) * voxels + n];
          if (stored !== png[n * channels + c])
            assert.fail(
              `${name} t ${t} c ${c} voxel ${n}: ${stored}, PNG ${png[n * channels + c]}`,
            );
        }
    }
  }
});

test('each coarser level is the 2×2×2 mean of the valid codes (half valid, else missing)', () => {
  for (const variable of Object.values(dataset.variables)) {
    const vector = variable.kind === 'vector';
    const expected = reduceReference(readStoreArray(path.join(out, variable.arrays[0])), vector);
    const level1 = readStoreArray(path.join(out, variable.arrays[1]));
    assert.deepEqual(level1.shape, expected.shape);
    assert.ok(Buffer.from(level1.codes).equals(Buffer.from(expected.codes)), variable.arrays[1]);
    // the building's block stays missing at level 1
    if (!vector) assert.equal(level1.codes[(0 * 3 + 0) * 33 * 35 + 15 * 35 + 10], 0);
  }
});

test('minmax holds each brick’s smallest and largest valid code', () => {
  for (const variable of Object.values(dataset.variables)) {
    const vector = variable.kind === 'vector';
    for (let level = 0; level < 2; level++) {
      const { shape, codes } = readStoreArray(path.join(out, variable.arrays[level]));
      const ranges = readStoreArray(path.join(out, variable.minmax[level]));
      const [lz, ly, lx] = shape.slice(-3);
      const bricks = [lz, ly, lx].map((n) => Math.ceil(n / 64));
      assert.deepEqual(ranges.shape, [2, ...(vector ? [3] : []), ...bricks, 2]);
      const channels = vector ? 3 : 1;
      for (let t = 0; t < 2; t++)
        for (let c = 0; c < channels; c++)
          for (let by = 0; by < bricks[1]; by++)
            for (let bx = 0; bx < bricks[2]; bx++) {
              let min = 0;
              let max = 0;
              for (let k = 0; k < lz; k++)
                for (let j = by * 64; j < Math.min(ly, by * 64 + 64); j++)
                  for (let i = bx * 64; i < Math.min(lx, bx * 64 + 64); i++) {
                    const code = codes[(((t * channels + c) * lz + k) * ly + j) * lx + i];
                    if (code === 0) continue;
                    if (min === 0 || code < min) min = code;
                    if (code > max) max = code;
                  }
              const at = 2 * (((t * channels + c) * bricks[1] + by) * bricks[2] + bx);
              assert.deepEqual([ranges.codes[at], ranges.codes[at + 1]], [min, max]);
            }
    }
  }
});

test('the metadata: Zarr v3 arrays, OME-Zarr multiscales in metres, CF attributes', () => {
  const read = (file) => JSON.parse(fs.readFileSync(path.join(out, file, 'zarr.json'), 'utf8'));
  const root = read('store.zarr');
  assert.equal(root.zarr_format, 3);
  assert.equal(root.node_type, 'group');
  const [temperature, wind] = root.attributes.ome.multiscales;
  assert.equal(root.attributes.ome.version, '0.5');
  assert.deepEqual(
    wind.axes.map((axis) => axis.name),
    ['t', 'c', 'z', 'y', 'x'],
  );
  assert.deepEqual(temperature.datasets[1], {
    path: '1/temperature',
    coordinateTransformations: [
      { type: 'scale', scale: [30, 6, 8, 8] },
      { type: 'translation', translation: [0, 13, 2004, 1004] },
    ],
  });
  const array = read('store.zarr/0/temperature');
  assert.equal(array.data_type, 'uint8');
  assert.deepEqual(array.chunk_grid.configuration.chunk_shape, [1, 64, 64, 64]);
  assert.deepEqual(array.codecs[1], { name: 'gzip', configuration: { level: 6 } });
  assert.deepEqual(array.dimension_names, ['t', 'z', 'y', 'x']);
  const [low, high] = dataset.variables.temperature.range;
  const { scale_factor: scale, add_offset: offset } = array.attributes;
  assert.ok(Math.abs(1 * scale + offset - low) < 1e-9);
  assert.ok(Math.abs(255 * scale + offset - high) < 1e-9);
  assert.equal(array.attributes._FillValue, 0);
  assert.deepEqual(read('store.zarr/0/wind').dimension_names, ['t', 'c', 'z', 'y', 'x']);
});

test('converting again over a Zarr dataset replaces all of its store (no .kept files)', () => {
  convertOk(out, ...flags, '--format', 'zarr', '--range', 'temperature=290:320');
  const kept = fs.readdirSync(out, { recursive: true }).filter((file) => file.endsWith('.kept'));
  assert.deepEqual(kept, []);
  // and back to PNG frames alone: the store goes with the old dataset
  convertOk(out, ...flags, '--format', 'png');
  assert.equal(fs.existsSync(path.join(out, 'store.zarr')), false);
});

test('the default format is png, zarr above 512³ voxels or where the atlas does not fit', () => {
  assert.equal(outputFormats(GRID.dimensions).zarr, false);
  assert.deepEqual(
    [outputFormats([1000, 1000, 200]).zarr, outputFormats([1000, 1000, 200]).png !== null],
    [true, true],
  );
  assert.equal(outputFormats([4000, 4000, 20]).png, null);
  assert.equal(storeLevelCount([1000, 1000, 200]), 5);
  assert.equal(storeLevelCount([64, 64, 64]), 1);
  const refused = runTool('tools/convert.js', [
    '--out',
    path.join(folder, 'x'),
    '--format',
    'nrrd',
  ]);
  assert.match(refused.stderr, /--format nrrd: expected png or zarr/);
});

test('datasetFiles lists the store’s metadata and every chunk it may hold', () => {
  const files = datasetFiles(dataset);
  assert.ok(files.includes('store.zarr/zarr.json'));
  assert.ok(files.includes('store.zarr/1/wind/c/1/0/0/0/0'));
  assert.ok(files.includes('store.zarr/0/wind_minmax/c/0/0/0/0/0/0'));
  assert.ok(files.includes('store.zarr/0/x/c/0'));
});
