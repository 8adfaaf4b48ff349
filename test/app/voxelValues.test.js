// The tools' values (src/app/voxelValues.js): exact from a dataset's values store, served over
// HTTP as a page reads it (a column is one chunk, NaN in the building, the chunks at the grid's
// edge cut right); exact from a foreign store's own float arrays (its fill value missing); and,
// for a dataset without values, the frame's codes decoded with their step stated.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../helpers/temporary.js';
import { serve } from '../helpers/browser.js';
import { FRAMES, VALUES_GRID, missing, valueAt, valuesDataset } from '../helpers/valuesDataset.js';
import { openValues } from '../../src/app/voxelValues.js';
import { FRAME_SOURCES } from '../../src/frames/index.js';
import { decodeValue, encodeValue } from '../../src/shared/valueEncoding.js';
import { arrayMetadata, writeChunk, writeZarrJson } from '../../tools/store/zarrJson.js';

const folder = temporaryFolder();
const [nx, , nz] = VALUES_GRID.dimensions;
const same = (actual, expected, what) =>
  Number.isNaN(expected)
    ? assert.ok(Number.isNaN(actual), `${what}: ${actual} where missing`)
    : assert.equal(actual, expected, what);

test('exact values from the values store: columns, voxels, series, edges and gaps', async () => {
  const { out, dataset } = valuesDataset(path.join(folder, 'exact'), '--quiet');
  const server = await serve({ '/': out });
  try {
    const values = openValues(dataset, `${server.origin}/`, 'temperature');
    assert.equal(values.exact, true);
    assert.equal(values.quantum, null);
    for (const [i, j] of [
      [0, 0],
      [39, 34],
      [33, 1],
      [4, 33],
      [31, 32],
    ]) {
      const column = await values.column(1, i, j);
      assert.equal(column.length, nz);
      column.forEach((v, k) => same(v, valueAt(i, j, k, 1), `(${i}, ${j}, ${k})`));
    }
    assert.ok(missing(4, 34, 0));
    same(await values.voxel(0, 4, 34, 0), NaN, 'in the building');
    same(await values.voxel(0, 4, 34, 2), valueAt(4, 34, 2, 0), 'above the building');
    const series = await values.series(39, 34, 2);
    assert.deepEqual(
      Array.from(series),
      [0, 1].map((t) => valueAt(39, 34, 2, t)),
    );
    // a column is one chunk read (a chunk of 3 × 32 × 32 values, then kept)
    const asked = server.requests.filter((url) => url.includes('/c/')).length;
    await values.column(1, 38, 33);
    assert.equal(server.requests.filter((url) => url.includes('/c/')).length, asked);
    await assert.rejects(values.column(FRAMES, 0, 0), RangeError);
    await assert.rejects(values.voxel(0, nx, 0, 0), /i = 40 is outside 0 … 39/);
  } finally {
    await server.close();
  }
});

test("a foreign store's float arrays are its values: exact, its fill value missing", async () => {
  // (t, z, y, x) = (2, 3, 5, 6) float32 in chunks of 1 × 2 × 4 × 4: a column crosses two chunks
  const store = path.join(folder, 'foreign.zarr');
  const shape = [2, 3, 5, 6];
  const chunks = [1, 2, 4, 4];
  const value = (t, k, j, i) => (i === 2 && j === 3 ? -999 : Math.fround(280 + t + k / 3 + j * i));
  writeZarrJson(
    path.join(store, 'theta'),
    arrayMetadata({
      shape,
      chunks,
      dimensions: ['time', 'z', 'y', 'x'],
      dataType: 'float32',
      attributes: { units: 'K', _FillValue: -999 },
    }),
  );
  for (let t = 0; t < 2; t++)
    for (let bz = 0; bz < 2; bz++)
      for (let by = 0; by < 2; by++)
        for (let bx = 0; bx < 2; bx++) {
          const data = new Float32Array(32).fill(NaN);
          for (let z = 0; z < 2; z++)
            for (let y = 0; y < 4; y++)
              for (let x = 0; x < 4; x++) {
                const [k, j, i] = [bz * 2 + z, by * 4 + y, bx * 4 + x];
                if (k < 3 && j < 5 && i < 6) data[(z * 4 + y) * 4 + x] = value(t, k, j, i);
              }
          writeChunk(path.join(store, 'theta'), [t, bz, by, bx], Buffer.from(data.buffer));
        }
  const dataset = {
    grid: { dimensions: [6, 5, 3], spacing: [1, 1, 1], origin: [0, 0, 0] },
    times: [0, 60],
    store: { path: '', format: 'foreign-zarr', levels: 1 },
    variables: { theta: { kind: 'scalar', units: 'K', range: [280, 310], encoding: 'uint8' } },
  };
  const server = await serve({ '/': store });
  try {
    const values = openValues(dataset, `${server.origin}/`, 'theta');
    assert.equal(values.exact, true);
    const column = await values.column(1, 5, 4);
    assert.deepEqual(
      Array.from(column),
      [0, 1, 2].map((k) => value(1, k, 4, 5)),
    );
    same(await values.voxel(0, 2, 3, 1), NaN, 'the fill value');
    assert.deepEqual(
      Array.from(await values.series(1, 2, 2)),
      [0, 1].map((t) => value(t, 2, 2, 1)),
    );
  } finally {
    await server.close();
  }
});

test('without values: the codes decoded, their step the quantum', async () => {
  const range = [300, 301.5];
  const code = (i, j, k) => (k === 0 && i === 1 ? 0 : encodeValue(300 + 0.01 * (i + j + k), range));
  const source = {
    kind: 'test',
    accepts: (url) => url.startsWith('http://codes.test/'),
    codes: async (url) => {
      const t = Number(/(\d+)\.png$/.exec(url)[1]);
      const codes = new Uint8Array(4 * 3 * 2);
      for (let k = 0; k < 2; k++)
        for (let j = 0; j < 3; j++)
          for (let i = 0; i < 4; i++)
            codes[i + 4 * (j + 3 * k)] = code(i, j, k) + (code(i, j, k) && t);
      return codes;
    },
  };
  FRAME_SOURCES.unshift(source);
  try {
    const dataset = {
      grid: { dimensions: [4, 3, 2], spacing: [1, 1, 1], origin: [0, 0, 0] },
      times: [0, 30],
      variables: {
        theta: { kind: 'scalar', range, encoding: 'uint8', frames: ['t/000.png', 't/001.png'] },
      },
    };
    const values = openValues(dataset, 'http://codes.test/', 'theta');
    assert.equal(values.exact, false);
    assert.equal(values.quantum, 1.5 / 254);
    const column = await values.column(0, 2, 1);
    assert.deepEqual(
      Array.from(column),
      [0, 1].map((k) => decodeValue(code(2, 1, k), range)),
    );
    same(await values.voxel(1, 1, 2, 0), NaN, 'code 0');
    const series = await values.series(3, 2, 1);
    assert.deepEqual(
      Array.from(series),
      [0, 1].map((t) => decodeValue(code(3, 2, 1) + t, range)),
    );
    // each is within half a code of the value coded
    assert.ok(Math.abs(column[1] - 300.04) <= values.quantum / 2 + 1e-12);
    assert.throws(() => openValues(dataset, 'http://codes.test/', 'wind'), /not a scalar/);
  } finally {
    FRAME_SOURCES.splice(FRAME_SOURCES.indexOf(source), 1);
  }
});

test('the values store of a conversion is left out with --no-values', () => {
  const { out, dataset } = valuesDataset(path.join(folder, 'none'), '--quiet', '--no-values');
  assert.equal(dataset.values, undefined);
  assert.equal(dataset.variables.temperature.values, undefined);
  assert.ok(!fs.existsSync(path.join(out, 'values.zarr')));
  assert.equal(openValues(dataset, 'http://example.test/', 'temperature').exact, false);
});
