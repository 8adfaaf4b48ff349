// Stores written by xarray with its defaults (Zarr v3 with zstd, Zarr v2 with blosc), read by
// Canyon's reader: the float values, NaN where xarray wrote NaN, and the dimension names.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { missingPython, runPython } from '../../tools/zarr/python.js';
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
