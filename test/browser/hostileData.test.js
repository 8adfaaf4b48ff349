// Data never executes: a dataset on another site opens only when the user says so, a
// dataset.json that smuggles markup into its numbers or paths is refused with a banner naming the
// key, and a buildings.x3d whose names and URLs hold markup is drawn without running any of it
// (x3dom's log writes text). Canyon's pages carry a content security policy with no inline or
// evaluated script.
import test from 'node:test';
import assert from 'node:assert/strict';
import { browserSkip, launchBrowser, serve } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { temporaryFolder } from '../helpers/temporary.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';

const PAYLOAD = '<img src=x onerror="window.pwned=(window.pwned||0)+1">';

/** Hostile variants of a small real dataset, in `folder`. */
function writeDatasets(folder) {
  const variant = smallDatasetVariants(folder);
  variant('atlas', (d) => (d.atlas.numberOfSlices = `3"></imagetextureatlas>${PAYLOAD}`));
  variant('buildings-path', (d) => (d.buildings = `x">${PAYLOAD}`));
  const attribute = PAYLOAD.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
  variant('buildings-markup', (d) => (d.buildings = 'buildings.x3d'), {
    'buildings.x3d': `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Interchange" version="3.3"><Scene>
<Shape DEF="${attribute}"><Appearance><ImageTexture url='"${attribute}"'></ImageTexture></Appearance>
<Box size="4 4 4"></Box></Shape>
<Shape USE="${attribute}"></Shape>
<Shape USE="missing${attribute}"></Shape>
</Scene></X3D>`,
  });
}

test(
  'data from a dataset never runs as script',
  { skip: browserSkip, timeout: 240000 },
  async (t) => {
    const folder = temporaryFolder();
    writeDatasets(folder);
    const vite = await startVite();
    // the datasets on a second server: another origin than the page's
    const other = await serve({ '/': folder });
    const browser = await launchBrowser();
    const open = async (name) => {
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      await page.goto(`${vite.origin}/?dataset=${encodeURIComponent(`${other.origin}/${name}/`)}`);
      await page.waitForSelector('#banner:not([hidden]) .confirm-origin', { timeout: 60000 });
      return { page, errors };
    };
    const answer = (page, label) =>
      page.evaluate((text) => {
        const button = [...document.querySelectorAll('.confirm-origin button')].find(
          (b) => b.textContent === text,
        );
        button.click();
      }, label);
    const bannerText = async (page) => {
      await page.waitForSelector('#banner:not([hidden]) .error', { timeout: 60000 });
      return page.evaluate(() => document.getElementById('banner').textContent);
    };
    const injected = (page) =>
      page.evaluate(() => ({
        pwned: window.pwned ?? 0,
        images: document.querySelectorAll('img').length,
      }));
    try {
      await t.test(
        'a dataset of another site waits for the user, and Cancel opens nothing',
        async () => {
          const { page } = await open('good');
          const text = await page.evaluate(() => document.getElementById('banner').textContent);
          assert.match(text, new RegExp(`another site, ${other.origin.replace(/[.:/]/g, '\\$&')}`));
          assert.equal(await page.evaluate(() => document.querySelector('x3d')), null);
          await answer(page, 'Cancel');
          assert.match(await bannerText(page), /Not opened: the dataset .* is on another site/);
          await page.close();
        },
      );

      for (const [name, key] of [
        ['atlas', 'atlas.numberOfSlices'],
        ['buildings-path', 'buildings'],
      ]) {
        await t.test(`markup in dataset.json's ${key} is refused, naming the key`, async () => {
          const { page, errors } = await open(name);
          await answer(page, 'Open it');
          const text = await bannerText(page);
          assert.match(text, new RegExp(`"${key.replace('.', '\\.')}" must be`));
          await new Promise((resolve) => setTimeout(resolve, 500));
          assert.deepEqual(await injected(page), { pwned: 0, images: 0 });
          assert.equal(await page.evaluate(() => document.querySelector('x3d')), null);
          assert.deepEqual(errors, []);
          await page.close();
        });
      }

      await t.test('markup in buildings.x3d names and URLs is logged as text', async () => {
        const { page } = await open('buildings-markup');
        await answer(page, 'Open it');
        await page.waitForFunction(() => (window.canyonViewer?.volume?.drawStats?.draws ?? 0) > 1, {
          timeout: 90000,
        });
        // x3dom has read the inline and logged what it could not resolve
        await page.waitForFunction(
          () => (globalThis.x3dom.debug.logContainer?.textContent ?? '').includes('onerror'),
          { timeout: 30000 },
        );
        await new Promise((resolve) => setTimeout(resolve, 500));
        assert.deepEqual(await injected(page), { pwned: 0, images: 0 });
        await page.close();
      });

      await t.test('the pages carry a content security policy without inline script', async () => {
        const page = await browser.newPage();
        for (const address of ['/', '/slices.html', '/hybrid.html']) {
          await page.goto(`${vite.origin}${address}`);
          const policy = await page.evaluate(
            () => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.content,
          );
          assert.match(policy ?? '', /script-src 'self'(;|$)/, address);
        }
        await page.close();
      });
    } finally {
      await browser.close();
      await other.close();
      await vite.close();
    }
  },
);
