// A dataset with files missing, served by the dev server as a user's would be: frames that fail
// are one banner line with their count (never a missing frame counted as loaded, as an HTML
// fallback page would be), and missing buildings say so instead of staying silent.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';
import { writePng } from '../../tools/io/pngFile.js';

// under public/datasets (git-ignored), so that the dev server serves them from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.broken-${process.pid}`);

test(
  'missing frames and buildings are told in the banner',
  { skip: browserSkip, timeout: 240000 },
  async (t) => {
    fs.mkdirSync(folder, { recursive: true });
    process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
    const variant = smallDatasetVariants(folder, 3);
    variant('frames', () => {}, { 'temperature/001.png': null, 'temperature/002.png': null });
    variant('buildings', (d) => (d.buildings = 'buildings.x3d'));
    variant('size', () => {});
    writePng(path.join(folder, 'size/temperature/000.png'), new Uint8Array(16), 4, 4, 1);
    const vite = await startVite();
    const browser = await launchBrowser();
    const open = async (name) => {
      const { page, errors } = await openViewer(
        browser,
        `${vite.origin}/?dataset=datasets/${path.basename(folder)}/${name}/`,
      );
      return { page, errors };
    };
    const bannerLines = (page) =>
      page.evaluate(() =>
        [...document.querySelectorAll('#banner > div')].map((d) => d.textContent),
      );
    try {
      await t.test(
        'two missing frames of three: one line, and they never count as loaded',
        async () => {
          const { page, errors } = await open('frames');
          await page.waitForFunction(
            () => document.getElementById('banner').textContent.includes('2 of 3 frames failed'),
            { timeout: 30000 },
          );
          const lines = await bannerLines(page);
          assert.equal(lines.length, 1, lines.join('\n'));
          assert.match(
            lines[0],
            /^2 of 3 frames failed: first the frame .*temperature\/00[12]\.png cannot be loaded \(HTTP 404\)/,
          );
          assert.equal(
            await page.evaluate(() => document.getElementById('frames-progress').textContent),
            'frames 1/3',
          );
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test('buildings.x3d named but missing: the banner says so', async () => {
        const { page, errors } = await open('buildings');
        await page.waitForFunction(
          () => document.getElementById('banner').textContent.includes('Cannot load the buildings'),
          { timeout: 30000 },
        );
        const lines = await bannerLines(page);
        assert.match(
          lines.join('\n'),
          /Cannot load the buildings .*buildings\.x3d \(HTTP 404\); the volume is shown without them/,
        );
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test('a frame of another size than the atlas says is named', async () => {
        const { page } = await open('size');
        await page.waitForFunction(
          () => document.getElementById('banner').textContent.includes('pixels, but dataset.json'),
          { timeout: 60000 },
        );
        const lines = await bannerLines(page);
        assert.match(
          lines.join('\n'),
          /temperature\/000\.png is 4×4 pixels, but dataset\.json's atlas says \d+×\d+/,
        );
        await page.close();
      });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
