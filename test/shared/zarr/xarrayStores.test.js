// Stores written by xarray with its defaults (Zarr v3 with zstd, Zarr v2 with blosc), read by
// Canyon's reader: the float values, NaN where xarray wrote NaN, and the dimension names.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { missingPython, runPython } from '../../tools/store/python.js';
import { openZarrArray } from '../../../src/shared/zarr/zarrArray.js';

const skip = missingPython(['xarray', 'zarr', 'numpy']);
const read = async (url) => (fs.existsSync(url) ? new Uint8Array(fs.readFileSync(url)) : null);

// values f(t, z, y, x) = t + z / 10 + y / 100 + x / 1000, NaN at (1, 2, 3, 4)
const WRITE = `
import sys, numpy as np, xarray as xr
t, z, y, x = np.meshgrid(np.arange(2), np.arange(3), np.arange(4), np.arange(5), indexing="ij")
theta = (t + z / 10 + y / 100 + x / 1000).astype("float32")
theta[1, 2, 3, 4] = np.nan
# a large chunk: Blosc's several blocks, each split into one stream per byte of the type
k, j, i = np.meshgrid(np.arange(32), np.arange(64), np.arange(96), indexing="ij")
big = np.sin(i / 7.0 + j / 11.0) * 10 + k
ds = xr.Dataset({"theta": (("time", "z", "y", "x"), theta), "big": (("k", "j", "i"), big.astype("float32"))})
ds.to_zarr(sys.argv[1] + "/v3.zarr", mode="w", zarr_format=3)
ds.to_zarr(sys.argv[1] + "/v2.zarr", mode="w", zarr_format=2)
`;

test('xarray stores with its default codecs', { skip }, async (t) => {
  const folder = temporaryFolder();
  const result = runPython(['-W', 'ignore', '-c', WRITE, folder]);
  assert.equal(result.status, 0, result.stderr);
  for (const version of ['v3', 'v2'])
    await t.test(version, async () => {
      const array = await openZarrArray(path.join(folder, `${version}.zarr`, 'theta'), { read });
      assert.deepEqual(array.dimensions, ['time', 'z', 'y', 'x']);
      const volume = await array.volume([1]);
      for (let z = 0; z < 3; z++)
        for (let y = 0; y < 4; y++)
          for (let x = 0; x < 5; x++) {
            const value = volume[(z * 4 + y) * 5 + x];
            if (z === 2 && y === 3 && x === 4) assert.ok(Number.isNaN(value));
            else assert.ok(Math.abs(value - (1 + z / 10 + y / 100 + x / 1000)) < 1e-6);
          }
      const big = await (
        await openZarrArray(path.join(folder, `${version}.zarr`, 'big'), { read })
      ).volume();
      let worst = 0;
      for (let k = 0; k < 32; k++)
        for (let j = 0; j < 64; j++)
          for (let i = 0; i < 96; i++) {
            const expected = Math.fround(Math.sin(i / 7 + j / 11) * 10 + k);
            worst = Math.max(worst, Math.abs(big[(k * 64 + j) * 96 + i] - expected));
          }
      assert.ok(worst < 1e-5, `the large chunk: off by ${worst}`);
    });
});

// a grid in kilometres with uneven heights, and one on latitude and longitude
const GRIDS = `
import sys, numpy as np, xarray as xr
t = np.zeros((3, 4, 5), "float32") + 300
km = xr.Dataset({"theta": (("z", "y", "x"), t)}, coords={
  "x": ("x", 0.5 + np.arange(5), {"units": "km"}), "y": ("y", 1.0 + 2 * np.arange(4), {"units": "km"}),
  "z": ("z", [1.0, 3.0, 7.0], {"units": "m"})})
km.to_zarr(sys.argv[1] + "/km.zarr", mode="w")
deg = xr.Dataset({"theta": (("z", "lat", "lon"), t)}, coords={
  "lon": ("lon", np.arange(5) * 0.1, {"units": "degrees_east"}), "lat": ("lat", np.arange(4) * 0.1, {"units": "degrees_north"})})
deg.to_zarr(sys.argv[1] + "/deg.zarr", mode="w")
`;

test('a store as a dataset: its grid in metres, or refused in degrees', { skip }, async () => {
  const { storeAsDataset } = await import('../../../src/shared/zarr/storeDataset.js');
  const { serve } = await import('../../../tools/support/chromium.js');
  const folder = temporaryFolder();
  const result = runPython(['-W', 'ignore', '-c', GRIDS, folder]);
  assert.equal(result.status, 0, result.stderr);
  const server = await serve({ '/': folder });
  try {
    const dataset = await storeAsDataset(`${server.origin}/km.zarr`);
    assert.deepEqual(dataset.grid.dimensions, [5, 4, 3]);
    assert.deepEqual(dataset.grid.spacing.slice(0, 2), [1000, 2000]);
    assert.deepEqual(dataset.grid.origin.slice(0, 2), [0, 0]);
    // centres 1, 3, 7 m: the bottom face 1 m under the first, each centre above it
    assert.deepEqual(dataset.grid.levels, [1, 3, 7]);
    assert.equal(dataset.grid.origin[2], 0);
    await assert.rejects(
      storeAsDataset(`${server.origin}/deg.zarr`),
      /lon is in "degrees_east", not metres/,
    );
  } finally {
    await server.close();
  }
});
