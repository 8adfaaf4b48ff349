// A dataset whose frames are in its Zarr store alone opens in the viewer with no choice made: the
// coarsest level first, refined to the grid, and then the same picture as the PNG atlases of the
// same data (the hybrid building test's geometry included: the block is missing in both); the
// probe reads the store's codes; the footer says the level of detail.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import {
  bricksComplete,
  differingPixels,
  openViewer,
  viewerPicture as view,
} from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { storeDatasets } from '../helpers/storeDataset.js';

// under public/datasets (git-ignored), so that the dev server serves it from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.store-${process.pid}`);

test('a dataset of a Zarr store alone', { skip: browserSkip, timeout: 300000 }, async () => {
  fs.rmSync(folder, { recursive: true, force: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  storeDatasets(folder);
  const vite = await startVite();
  const browser = await launchBrowser();
  const address = (name) =>
    `${vite.origin}/?dataset=datasets/${path.basename(folder)}/${name}/&hide=wind`;
  try {
    const png = await openViewer(browser, address('png'));
    const expected = await view(png.page);
    await png.page.close();

    const { page, errors } = await openViewer(browser, address('store'));
    await bricksComplete(page);
    const facts = await page.evaluate(() => ({
      node: document.querySelector('#volume > imagetexture3d') !== null,
      detail: (window.canyonViewer.detail.update(), document.getElementById('detail').textContent),
    }));
    assert.deepEqual(facts, { node: true, detail: 'full detail' });
    const actual = await view(page);
    const differing = differingPixels(actual, expected);
    assert.ok(
      differing <= actual.data.length / 4 / 1000,
      `${differing} pixels differ from the PNG atlases' picture`,
    );
    // the probe reads the store: looking at the middle of the view it finds a value in kelvin
    const probed = await page.evaluate(async () => {
      const canvas = document.querySelector('#scene canvas');
      const result = await window.canyonViewer.probe.probeAt(canvas.width / 2, canvas.height / 2);
      return result && { kind: result.kind, value: result.value };
    });
    assert.ok(
      probed && (probed.kind === 'building' || Number.isFinite(probed.value)),
      JSON.stringify(probed),
    );
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    await browser.close();
    await vite.close();
  }
});

test(
  'uneven layers stay at their heights at every level of a store',
  { skip: browserSkip, timeout: 300000 },
  async () => {
    const uneven = path.join(REPOSITORY, `public/datasets/.store-levels-${process.pid}`);
    fs.rmSync(uneven, { recursive: true, force: true });
    process.on('exit', () => fs.rmSync(uneven, { recursive: true, force: true }));
    storeDatasets(uneven, 1);
    // stretched layers: 1 m at the ground, growing upward (12 of them, centres above the bottom)
    const levels = [];
    for (let k = 0, face = 0, dz = 1; k < 12; k++, face += dz, dz *= 1.25)
      levels.push(face + dz / 2);
    for (const name of ['png', 'store']) {
      const file = path.join(uneven, name, 'dataset.json');
      const dataset = JSON.parse(fs.readFileSync(file, 'utf8'));
      dataset.grid.levels = levels;
      fs.writeFileSync(file, JSON.stringify(dataset));
    }
    const vite = await startVite();
    const browser = await launchBrowser();
    const address = (name) =>
      `${vite.origin}/?dataset=datasets/${path.basename(uneven)}/${name}/&hide=wind`;
    try {
      const png = await openViewer(browser, address('png'));
      const expected = await view(png.page);
      await png.page.close();
      const page = await browser.newPage();
      const said = [];
      page.on('console', (message) => message.type() === 'error' && said.push(message.text()));
      await page.setViewport({ width: 1200, height: 800 });
      await page.goto(address('store'));
      await bricksComplete(page);
      const actual = await view(page);
      const differing = differingPixels(actual, expected);
      assert.ok(differing <= actual.data.length / 4 / 1000, `${differing} pixels differ`);
      // the coarser levels drew on the grid's level map: nothing was refused on the way
      assert.deepEqual(
        said.filter((text) => /levels/.test(text)),
        [],
      );
      await page.close();
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
