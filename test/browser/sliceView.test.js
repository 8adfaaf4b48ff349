// The slice view (slices.html) reads as the sections do: a signed quantity through a diverging
// map, symmetric about 0 and white there, a positive one through viridis; its readout under a
// still mouse follows the level drawn (another frame, level or variable), printed to the codes'
// step (issue 22: signed u was drawn in viridis, and the readout kept the last level's value).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';

// under public/datasets (git-ignored), so that the dev server serves them from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.slices-${process.pid}`);

/** The slice page of a variant, once drawn. */
async function slicePage(browser, origin, name) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(`${origin}/slices.html?dataset=datasets/${path.basename(folder)}/${name}/`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', { timeout: 60000 });
  return { page, errors };
}

/** The legend's colour at a share (0..1) of its width. */
const legendAt = (page, share) =>
  page.evaluate((at) => {
    const legend = document.getElementById('legend');
    const x = Math.round(at * (legend.width - 1));
    return Array.from(legend.getContext('2d').getImageData(x, 8, 1, 1).data.slice(0, 3));
  }, share);

test(
  'the slice view: its map by the sign, its readout following the level',
  { skip: browserSkip, timeout: 240000 },
  async () => {
    fs.mkdirSync(folder, { recursive: true });
    process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
    const variant = smallDatasetVariants(folder, 2);
    // the same codes over a range across 0: a signed quantity
    variant('signed', (dataset) => (dataset.variables.temperature.range = [-5.5, 5.5]));
    const vite = await startVite();
    const browser = await launchBrowser();
    try {
      const signed = await slicePage(browser, vite.origin, 'signed');
      const middle = await legendAt(signed.page, 0.5);
      middle.forEach((channel) => assert.ok(channel > 235, `white at 0: ${middle}`));
      const [low, high] = [await legendAt(signed.page, 0), await legendAt(signed.page, 1)];
      assert.ok(low[2] > low[0] + 40, `blue below 0: ${low}`);
      assert.ok(high[0] > high[2] + 40, `red above 0: ${high}`);
      // the readout under a still mouse, then the next frame drawn under it
      const box = await (await signed.page.$('#slice')).boundingBox();
      await signed.page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
      const before = await signed.page.$eval('#probe', (probe) => probe.textContent);
      assert.match(before, /^x \d+(\.\d+)?, y \d+(\.\d+)?: -?\d+\.\d{3}/, before);
      await signed.page.$eval('#frame', (input) => {
        input.value = '1';
        input.dispatchEvent(new Event('input'));
      });
      await signed.page.waitForFunction(
        (text) => document.getElementById('probe').textContent !== text,
        { timeout: 30000 },
        before,
      );
      assert.deepEqual(signed.errors, []);
      await signed.page.close();

      const plain = await slicePage(browser, vite.origin, 'good');
      const start = await legendAt(plain.page, 0);
      assert.deepEqual(start, [68, 1, 84], 'viridis, from its dark end');
      assert.deepEqual(plain.errors, []);
      await plain.page.close();
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
