// The converter's values store (values.zarr, tools/store/valuesStore.js): each scalar's exact
// float32 values in chunks of whole columns, the files it writes exactly those dataset.json names
// (so a re-conversion replaces them), and on the real PALM file (../shared/data/palm, see its
// SOURCES.md; skipped, saying so, when absent) the file's own values at their heights, missing
// inside the buildings and underground.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { sharedData } from '../../helpers/sharedData.js';
import { convertOk } from '../../helpers/runTool.js';
import { VALUES_GRID, valueAt, valuesDataset } from '../../helpers/valuesDataset.js';
import { openZarrArray } from '../../../src/shared/zarr/zarrArray.js';
import { datasetFiles } from '../../../src/shared/dataset/contract.js';
import { layerCentre } from '../../../src/shared/levels.js';
import { datasetFileCount } from '../../../tools/convert/conversionLimits.js';
import { readHdf5 } from '../../helpers/hdf5File.js';

const folder = temporaryFolder();
const FILL = -999999;

/** A values array of a dataset folder, read from the disk as a page reads it over HTTP. */
function valuesArray(out, dataset, name) {
  const read = async (file) => (fs.existsSync(file) ? new Uint8Array(fs.readFileSync(file)) : null);
  return openZarrArray(path.join(out, dataset.variables[name].values), { read });
}

/** Every file under a folder, relative to `root`. */
function filesUnder(root, relative) {
  return fs
    .readdirSync(path.join(root, relative), { recursive: true, withFileTypes: true })
    .filter((entry) => entry.isFile())
    .map((entry) => path.relative(root, path.join(entry.parentPath ?? entry.path, entry.name)));
}

test('each scalar: float32 (t, z, y, x) in chunks of whole columns, exact, NaN missing', async () => {
  const { out, dataset } = valuesDataset(path.join(folder, 'small'), '--quiet');
  const [nx, ny, nz] = VALUES_GRID.dimensions;
  assert.deepEqual(dataset.values, { path: 'values.zarr', format: 'zarr-v3', chunk: [nz, 32, 32] });
  assert.equal(dataset.variables.temperature.values, 'values.zarr/temperature');
  const metadata = JSON.parse(
    fs.readFileSync(path.join(out, 'values.zarr/temperature/zarr.json'), 'utf8'),
  );
  assert.deepEqual(metadata.shape, [2, nz, ny, nx]);
  assert.deepEqual(metadata.chunk_grid.configuration.chunk_shape, [1, nz, 32, 32]);
  assert.equal(metadata.data_type, 'float32');
  assert.equal(metadata.fill_value, 'NaN');
  assert.deepEqual(metadata.dimension_names, ['t', 'z', 'y', 'x']);
  assert.deepEqual(
    metadata.codecs.map((codec) => codec.name),
    ['bytes', 'gzip'],
  );
  assert.deepEqual(metadata.attributes['canyon:heights'], [1, 3, 5]);
  const group = JSON.parse(fs.readFileSync(path.join(out, 'values.zarr/zarr.json'), 'utf8'));
  assert.deepEqual(group.consolidated_metadata.metadata.temperature, metadata);
  // every value, the chunks at the grid's edge cut at it (x 32..39, y 32..34 in the second ones)
  const array = await valuesArray(out, dataset, 'temperature');
  for (let t = 0; t < 2; t++) {
    const volume = await array.volume([t]);
    let differing = 0;
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          const [actual, expected] = [volume[i + nx * (j + ny * k)], valueAt(i, j, k, t)];
          if (!(actual === expected || (Number.isNaN(actual) && Number.isNaN(expected))))
            differing++;
        }
    assert.equal(differing, 0, `frame ${t}`);
  }
  // the padding past the grid's edge is NaN, as Zarr's fill value
  const edge = await array.chunk([0, 0, 1, 1]);
  assert.ok(Number.isNaN(edge[(0 * 32 + 3) * 32 + 8]), 'x 40 is past the grid');
  assert.equal(edge[(0 * 32 + 2) * 32 + 7], valueAt(39, 34, 0, 0));
});

test('dataset.json names every file of the store, so a re-conversion replaces them', () => {
  const { out, dataset } = valuesDataset(path.join(folder, 'files'), '--quiet');
  const named = datasetFiles(dataset).filter((file) => file.startsWith('values.zarr/'));
  assert.deepEqual(named.sort(), filesUnder(out, 'values.zarr').sort());
  // 2 frames × 2 × 2 chunks, the array's zarr.json and the group's
  assert.equal(named.length, 8 + 2);
  assert.equal(datasetFileCount(dataset), datasetFiles(dataset).length);
  // converted again without values: the old store goes, a file of the user's stays
  fs.writeFileSync(path.join(out, 'notes.txt'), 'mine');
  const again = convertOk(
    out,
    '--var',
    `temperature=${path.join(folder, 'files')}/T_*.txt`,
    '--no-values',
  );
  assert.equal(again.values, undefined);
  assert.ok(!fs.existsSync(path.join(out, 'values.zarr')), 'the old values store is gone');
  assert.equal(fs.readFileSync(path.join(out, 'notes.txt'), 'utf8'), 'mine');
});

const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const staticDriver = sharedData('palm/urban_environment_static');
test(
  "PALM: theta and the wind's speed are the file's values at zu_3d's heights, missing in the buildings",
  { skip: palm.skip || staticDriver.skip },
  async () => {
    const out = path.join(folder, 'palm');
    const vars = ['theta', 'u', 'v', 'w'].flatMap((name) => [
      '--var',
      `${name}=${palm.file}:${name}`,
    ]);
    const dataset = convertOk(out, ...vars, '--wind', 'u,v,w', '--buildings', staticDriver.file);
    const file = await readHdf5(palm.file, ['theta', 'u', 'v', 'w', 'zu_3d']);
    const [nx, ny, nz] = dataset.grid.dimensions;
    assert.deepEqual([nx, ny, nz], [20, 20, 61]);
    // (the vector has no values: its components are not variables of the dataset; θ's level
    // anomaly, derived by default, has them too)
    assert.deepEqual(
      Object.keys(dataset.variables).filter((name) => dataset.variables[name].values),
      ['theta', 'wind_speed', 'theta_anomaly'],
    );
    // layer k is the file's level k + 1 (its ghost level 0 dropped): at zu_3d's height above
    // origin_z (4 m, the grid's bottom face)
    const theta = await valuesArray(out, dataset, 'theta');
    const heights = theta.attributes['canyon:heights'];
    for (let k = 0; k < nz; k++) {
      assert.equal(heights[k], file.zu_3d[k + 1], `layer ${k}`);
      assert.equal(layerCentre(dataset.grid, k), file.zu_3d[k + 1]);
    }
    const speed = await valuesArray(out, dataset, 'wind_speed');
    const at = (name, t, i, j, k) => file[name][i + nx * (j + ny * (k + 1 + 62 * t))];
    let compared = 0;
    let inside = 0;
    for (const t of [0, 3, 5]) {
      const [a, b] = [await theta.volume([t]), await speed.volume([t])];
      for (let k = 0; k < nz; k++)
        for (let j = 0; j < ny; j++)
          for (let i = 0; i < nx; i++) {
            const n = i + nx * (j + ny * k);
            const value = at('theta', t, i, j, k);
            if (value === FILL) {
              assert.ok(Number.isNaN(a[n]) && Number.isNaN(b[n]), `(${i}, ${j}, ${k}) missing`);
              inside++;
              continue;
            }
            assert.ok(Math.abs(a[n] - value) <= 1e-4, `theta (${i}, ${j}, ${k}) t ${t}: ${a[n]}`);
            const wind = Math.hypot(...['u', 'v', 'w'].map((c) => at(c, t, i, j, k)));
            assert.ok(Math.abs(b[n] - wind) <= 1e-4, `speed (${i}, ${j}, ${k}) t ${t}: ${b[n]}`);
            compared++;
          }
    }
    assert.ok(compared > 60000, `${compared} values compared`);
    // the buildings' cells (10, 20, 30 and 40 m high) are missing, not values
    assert.ok(inside > 500, `${inside} voxels inside the buildings`);
  },
);
