// python/canyon_zarr.py's to_canyon() writes the codes the Node converter writes (issue 12): one
// input, float32 in a NetCDF-3 file for `npm run convert` and as raw files for xarray, converted
// both ways; every array of every level and its brick ranges must be identical. Skipped, saying
// why, without python3, zarr, xarray or dask.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { convertOk } from '../../helpers/runTool.js';
import { axis, writeNetcdfFile } from '../../helpers/netcdfRun.js';
import { readStoreArray } from '../../../tools/store/storeReader.js';
import { validateDataset } from '../../../src/shared/dataset/contract.js';
import { missingPython, runPython } from './python.js';

const skip = missingPython(['zarr', 'numpy', 'xarray', 'dask']);
if (skip) console.log(`# skipped: ${skip}`);

const [nx, ny, nz] = [70, 66, 5];
const FRAMES = 2;
const NAMES = ['temperature', 'u', 'v', 'w'];

/** Frame-major float32 values of each variable, missing (NaN) in a block and here and there. */
function fields() {
  const missing = (i, j, k) =>
    (i >= 10 && i < 30 && j >= 20 && j < 41 && k < 3) || (i * 7 + j * 3 + k) % 29 === 0;
  const value = [
    (i, j, k, t) => 300 + 0.1 * i + 0.05 * j - 0.5 * k + t + Math.sin(i * j) * 0.3,
    (i, j, k, t) => Math.sin(i / 5 + t) * 3,
    (i, j) => Math.cos(j / 6) * 3,
    (i, j, k) => (0.1 * k - 0.2) * 3 + Math.sin(i + j) * 1e-3,
  ];
  return NAMES.map((_, n) => {
    const values = new Float32Array(FRAMES * nz * ny * nx);
    for (let t = 0, at = 0; t < FRAMES; t++)
      for (let k = 0; k < nz; k++)
        for (let j = 0; j < ny; j++)
          for (let i = 0; i < nx; i++, at++)
            values[at] = missing(i, j, k) ? NaN : value[n](i, j, k, t);
    return values;
  });
}

function writeInputs(folder, values) {
  const lattice = (n, step, first) => Array.from({ length: n }, (_, i) => first + i * step);
  const netcdf = writeNetcdfFile(path.join(folder, 'run.nc'), {
    version: 2,
    record: 'time',
    axes: {
      time: axis([0, 60], { units: 'seconds' }),
      z: axis(lattice(nz, 3, 1.5), { units: 'm' }),
      y: axis(lattice(ny, 4, 2002), { units: 'm' }),
      x: axis(lattice(nx, 4, 1002), { units: 'm' }),
    },
    variables: NAMES.map((name, n) => ({
      name,
      dimensions: ['time', 'z', 'y', 'x'],
      type: 'float',
      data: values[n],
      attributes: { units: name === 'temperature' ? 'K' : 'm/s' },
    })),
  });
  const raws = Object.fromEntries(
    NAMES.map((name, n) => {
      const file = path.join(folder, `${name}.f32`);
      fs.writeFileSync(file, Buffer.from(values[n].buffer));
      return [name, file];
    }),
  );
  return { netcdf, raws };
}

test('to_canyon writes the same codes, levels and brick ranges as the converter', { skip }, () => {
  const folder = temporaryFolder();
  const { netcdf, raws } = writeInputs(folder, fields());
  const node = path.join(folder, 'node');
  const dataset = convertOk(
    node,
    ...NAMES.flatMap((name) => ['--var', `${name}=${netcdf}:${name}`]),
    '--wind',
    'u,v,w',
    '--format',
    'zarr',
    // (Python's to_canyon derives no level anomaly yet: issue 25, one set of conventions)
    '--no-anomaly',
  );
  const python = path.join(folder, 'python');
  const spec = path.join(folder, 'spec.json');
  fs.writeFileSync(
    spec,
    JSON.stringify({
      out: python,
      dimensions: [nx, ny, nz],
      frames: FRAMES,
      fields: raws,
      wind: ['u', 'v', 'w'],
      spacing: dataset.grid.spacing,
      origin: dataset.grid.origin,
      times: dataset.times,
    }),
  );
  const result = runPython(['test/tools/store/to_canyon_case.py', spec], 300000);
  assert.equal(result.status, 0, result.stderr);
  const written = validateDataset(
    JSON.parse(fs.readFileSync(path.join(python, 'dataset.json'), 'utf8')),
  );
  assert.deepEqual(written.store, dataset.store);
  assert.deepEqual(written.grid.dimensions, dataset.grid.dimensions);
  assert.deepEqual(Object.keys(written.variables), Object.keys(dataset.variables));
  for (const [name, variable] of Object.entries(dataset.variables)) {
    assert.deepEqual(written.variables[name].range, variable.range, `${name}: the range`);
    for (const field of ['arrays', 'minmax'])
      variable[field].forEach((array, level) => {
        const ours = readStoreArray(path.join(node, array));
        const theirs = readStoreArray(path.join(python, written.variables[name][field][level]));
        assert.deepEqual(theirs.shape, ours.shape, array);
        const differ = ours.codes.findIndex((code, n) => code !== theirs.codes[n]);
        assert.equal(differ, -1, `${array}: code ${differ} differs`);
      });
  }
});
