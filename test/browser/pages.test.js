// The pages Canyon ships, X3DOM's own volume markup and the seed paper's Madrid data, rendered in
// headless Chromium: each must draw its volume (with its buildings) and match its golden image
// (test/golden, budget in test/golden/budget.json); screenshots go to test/output/.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { browserSkip, coverage, launchBrowser, serve } from '../helpers/browser.js';
import { trustDatasetOrigins } from '../../tools/support/chromium.js';
import { startVite } from '../helpers/viteServer.js';
import { makeSample } from '../../tools/sample.js';
import { madridDataset, MADRID } from '../../tools/fixtures/madridDataset.js';
import { assertGolden } from '../helpers/golden.js';
import { temporaryFolder } from '../helpers/temporary.js';
import { regionShare } from '../helpers/regions.js';

const output = path.join(REPOSITORY, 'test/output');
const sample = path.join(REPOSITORY, 'public/datasets/sample/dataset.json');

async function open(browser, url, { width, height, ready, trust = [] }) {
  const page = await browser.newPage();
  await trustDatasetOrigins(page, trust);
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.setViewport({ width, height });
  await page.goto(url);
  await page.waitForFunction(ready, { timeout: 90000 });
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
  return { page, errors };
}

async function shot(page, name, clip) {
  const file = path.join(output, `${name}.png`);
  await page.screenshot({ path: file, clip });
  return PNG.sync.read(fs.readFileSync(file));
}

test('shipped pages and X3DOM markup render their volumes', { skip: browserSkip }, async (t) => {
  fs.mkdirSync(output, { recursive: true });
  // the pages show the sample dataset, as npm start makes it
  if (!fs.existsSync(sample)) await makeSample({ quiet: true });
  const vite = await startVite();
  const browser = await launchBrowser();
  const version = await browser.version();
  const volumeDrawn = (id) =>
    `(document.getElementById('${id}')?._x3domNode?.drawStats?.draws ?? 0) > 0`;
  try {
    await t.test('the sample district: temperature volume with its buildings', async () => {
      const { page, errors } = await open(browser, `${vite.origin}/hybrid.html`, {
        width: 800,
        height: 600,
        ready: volumeDrawn('temperature'),
      });
      const png = await shot(page, 'hybrid-sample', { x: 0, y: 0, width: 800, height: 600 });
      await page.close();
      assert.deepEqual(errors, []);
      assert.ok(coverage(png.data, [20, 23, 26], 30) > 0.1, 'the district fills part of the view');
      assertGolden('sample-district', png, version);
    });

    const paperFunction = sharedData('madrid-aqm/initTransferColors_aqm.json');
    await t.test(
      "the seed paper's Madrid slices with its own 18-point transfer function",
      { skip: paperFunction.skip },
      async () => {
        const folder = await madridDataset(path.join(temporaryFolder(), 'madrid'));
        const data = await serve({ '/': folder, '/presets/': MADRID });
        const query = new URLSearchParams({
          dataset: `${data.origin}/`,
          preset: `${data.origin}/presets/initTransferColors_aqm.json`,
          // the campus's air lies in codes 150..180 (307-309 K): the window spreads the 16
          // points over it, as the paper's window-level editor does
          window: '150:180',
          opacity: '0.3',
        });
        const { page, errors } = await open(
          browser,
          `${vite.origin}/tools/bench/render.html?${query}`,
          { width: 800, height: 600, ready: 'window.ready === true', trust: [data.origin] },
        ).finally(() => data.close());
        const png = await shot(page, 'madrid-paper-function', {
          x: 0,
          y: 0,
          width: 800,
          height: 600,
        });
        await page.close();
        assert.deepEqual(errors, []);
        assert.ok(coverage(png.data, [0, 0, 0], 30) > 0.2, 'the campus fills part of the view');
        assertGolden('madrid-paper-function', png, version);
      },
    );

    await t.test("the seed paper's Figure 2 markup, as written", async () => {
      const { page, errors } = await open(browser, `${vite.origin}/figure2/index.html`, {
        width: 600,
        height: 620,
        // the temperature drawn, and the wind's streamlines in (both VolumeData have id "volume")
        ready: () =>
          [...document.querySelectorAll('volumedata')].every(
            (element) =>
              element._x3domNode?.drawStats?.draws > 0 || element._x3domNode?.streamlines,
          ),
      });
      const message = await page.evaluate(
        () => document.querySelector('.canyon-errors')?.textContent ?? '',
      );
      // the markup as written shows x3dom's log, statistics (timings) and loading progress: not in
      // the golden image
      await page.addStyleTag({
        content:
          '.x3dom-log, #x3dom-state-viewer, .canyon-errors { visibility: hidden !important }',
      });
      const png = await shot(page, 'figure2', { x: 8, y: 66, width: 500, height: 500 });
      await page.close();
      assert.deepEqual(errors, []);
      assert.equal(message, '', 'no error: both volumes of the figure draw');
      assert.ok(coverage(png.data, [0, 0, 0], 30) > 0.15, 'the volume and the buildings show');
      assertGolden('figure2', png, version);
    });

    const teapot = sharedData('atlas/lebarba_teapot.raw.png');
    await t.test(
      'X3DOM volume markup with a 4096² CT atlas of 16 × 16 slices',
      { skip: teapot.skip },
      async () => {
        const data = await serve({ '/': path.dirname(teapot.file) });
        const atlas = `${data.origin}/${path.basename(teapot.file)}`;
        const url = `${vite.origin}/test/browser/pages/x3domAtlas.html?atlas=${encodeURIComponent(atlas)}`;
        const { page, errors } = await open(browser, url, {
          width: 400,
          height: 400,
          ready: 'window.drawn === true',
        }).finally(() => data.close());
        const png = await shot(page, 'x3dom-ct-atlas', { x: 0, y: 0, width: 400, height: 400 });
        await page.close();
        assert.deepEqual(errors, []);
        // the teapot's body in the middle is grey (the CT atlas's codes), and the margin
        // around the volume's box the black of the background
        const grey = ([r, g, b]) =>
          Math.min(r, g, b) > 30 && Math.max(r, g, b) - Math.min(r, g, b) < 12;
        const body = regionShare(png, [150, 140, 250, 230], grey);
        assert.ok(body > 0.9, `${(body * 100).toFixed(1)} % of the teapot's body is grey`);
        const lit = ([r, g, b]) => Math.max(r, g, b) > 30;
        for (const margin of [
          [0, 0, 400, 60],
          [0, 300, 400, 400],
          [0, 0, 60, 400],
          [340, 0, 400, 400],
        ])
          assert.equal(regionShare(png, margin, lit), 0, `nothing drawn at ${margin}`);
        assertGolden('x3dom-ct-atlas', png, version);
      },
    );
  } finally {
    await browser.close();
    await vite.close();
  }
});
