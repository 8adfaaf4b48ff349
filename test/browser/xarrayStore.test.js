// A Zarr store written by xarray with its defaults opens in the viewer as it is (issue 12: stores
// written by others): the grid from its coordinates, the times from its time coordinate, the
// range from the first frame or the address, and a probe's value that of the data.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { missingPython, runPython } from '../tools/store/python.js';

const folder = path.join(REPOSITORY, `public/datasets/.xarray-${process.pid}`);
const skip = browserSkip || missingPython(['xarray', 'zarr', 'numpy']);

// theta = 300 + x / 10 (K) over 24 × 16 × 6 cells of 4 m (z at 2, 6, … 22 m), two frames 60 s
// apart, the second 1 K warmer
const WRITE = `
import sys, numpy as np, xarray as xr
x = 2.0 + 4 * np.arange(24); y = 2.0 + 4 * np.arange(16); z = 2.0 + 4 * np.arange(6)
theta = 300 + np.broadcast_to(x / 10, (2, 6, 16, 24)).astype("float32").copy()
theta[1] += 1
ds = xr.Dataset({"theta": (("time", "z", "y", "x"), theta, {"units": "K", "long_name": "potential temperature"})},
  coords={"x": x, "y": y, "z": z, "time": ("time", [0.0, 60.0], {"units": "seconds"})})
ds.to_zarr(sys.argv[1], mode="w")
`;

test('an xarray store opens in the viewer as it is', { skip, timeout: 240000 }, async () => {
  fs.rmSync(folder, { recursive: true, force: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  const result = runPython(['-W', 'ignore', '-c', WRITE, path.join(folder, 'run.zarr')]);
  assert.equal(result.status, 0, result.stderr);
  const vite = await startVite();
  const browser = await launchBrowser();
  try {
    const { page, errors } = await openViewer(
      browser,
      `${vite.origin}/?dataset=datasets/${path.basename(folder)}/run.zarr&range=theta:300:310`,
    );
    const facts = await page.evaluate(() => {
      const { dataset } = window.canyonViewer;
      return {
        grid: dataset.grid,
        times: dataset.times,
        theta: dataset.variables.theta,
        status: document.getElementById('status')?.textContent ?? '',
      };
    });
    assert.deepEqual(facts.grid, {
      dimensions: [24, 16, 6],
      spacing: [4, 4, 4],
      origin: [0, 0, 0],
    });
    assert.deepEqual(facts.times, [0, 60]);
    assert.deepEqual(
      [facts.theta.units, facts.theta.longName, facts.theta.range],
      ['K', 'potential temperature', [300, 310]],
    );
    // the top voxel of the column in the view's middle: theta = 300 + x / 10 there
    const probed = await page.evaluate(async () => {
      const canvas = document.querySelector('#scene canvas');
      return window.canyonViewer.probe.probeAt(canvas.width / 2, canvas.height / 2);
    });
    assert.ok(probed && Number.isFinite(probed.value), JSON.stringify(probed));
    const x = 2 + 4 * probed.voxel[0];
    assert.ok(
      Math.abs(probed.value - (300 + x / 10)) <= 10 / 254 / 2 + 1e-9,
      JSON.stringify(probed),
    );
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    await browser.close();
    await vite.close();
  }
});
