// zarr-python and xarray read the converter's store as it is (issue 12): the same codes, the
// metadata, the CF decoding. Skipped, saying why, where python3 or zarr is not installed.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { convertOk } from '../../helpers/runTool.js';
import { readStoreArray } from '../../../tools/store/storeReader.js';
import { decodeValue } from '../../../src/shared/valueEncoding.js';
import { GRID, writeZarrRun } from './zarrRun.js';
import { missingPython, runPython } from './python.js';

const skip = missingPython(['zarr', 'numpy']);
if (skip) console.log(`# skipped: ${skip}`);

/** One conversion, read once by read_store.py: the dataset, the store, and what Python found. */
function readByPython() {
  const folder = temporaryFolder();
  const out = path.join(folder, 'zarr');
  const dataset = convertOk(out, ...writeZarrRun(path.join(folder, 'run')), '--format', 'zarr');
  const read = path.join(folder, 'read');
  const result = runPython(['python/read_store.py', out, read]);
  assert.equal(result.status, 0, result.stderr);
  const report = JSON.parse(fs.readFileSync(path.join(read, 'report.json'), 'utf8'));
  return { dataset, out, read, report };
}
const found = skip ? null : readByPython();

test('zarr-python reads the store: the codes and the metadata, as written', { skip }, () => {
  const { dataset, out, read, report } = found;
  for (const [name, variable] of Object.entries(dataset.variables)) {
    for (const field of ['arrays', 'minmax'])
      variable[field].forEach((array, level) => {
        const node = readStoreArray(path.join(out, array));
        const suffix = field === 'minmax' ? '_minmax' : '';
        const python = fs.readFileSync(path.join(read, `${name}${suffix}.${level}.u8`));
        assert.deepEqual(report.arrays[array].shape, node.shape, array);
        assert.equal(report.arrays[array].dtype, 'uint8');
        assert.ok(python.equals(Buffer.from(node.codes)), `${array}: the codes differ`);
      });
    const vector = variable.kind === 'vector';
    assert.deepEqual(report.arrays[variable.arrays[0]].dimension_names, [
      't',
      ...(vector ? ['c'] : []),
      'z',
      'y',
      'x',
    ]);
    assert.equal(report.arrays[variable.arrays[0]].attributes.long_name, variable.longName ?? name);
  }
  assert.equal(report.root.ome.version, '0.5');
  assert.deepEqual(
    report.root.ome.multiscales.map((multiscale) => multiscale.name),
    Object.keys(dataset.variables),
  );
});

test('xarray opens a level as a Dataset and decodes the codes to values', { skip }, (t) => {
  const why = missingPython(['xarray']);
  if (why) return t.skip(why);
  const { dataset, out } = found;
  const { xarray } = found.report;
  const [nx, ny, nz] = GRID.dimensions;
  assert.deepEqual([xarray.dims.x, xarray.dims.y, xarray.dims.z, xarray.dims.t], [nx, ny, nz, 2]);
  assert.deepEqual(xarray.vector_dims.wind, ['t', 'c', 'z', 'y', 'x']);
  // voxel centres in metres from the origin (1000, 2000, 10), 4 × 4 × 3 m cells
  assert.deepEqual(xarray.coords.x.slice(0, 2), [1002, 1006]);
  assert.deepEqual(xarray.coords.z.slice(0, 2), [11.5, 14.5]);
  assert.deepEqual(xarray.coords.t, dataset.times);
  for (const [name, row] of Object.entries(xarray.rows)) {
    const { codes } = readStoreArray(path.join(out, dataset.variables[name].arrays[0]));
    const { range } = dataset.variables[name];
    row.forEach((value, i) => {
      const expected = decodeValue(codes[i], range);
      if (Number.isNaN(expected)) assert.equal(value, null, `${name} x ${i}: missing`);
      else assert.ok(Math.abs(value - expected) < 1e-9 * Math.abs(expected), `${name} x ${i}`);
    });
  }
});
