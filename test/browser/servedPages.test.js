// What the dev server serves (issue 21, item 1): every response carries Canyon's policy as a
// header, frame-ancestors included, so no page runs script from a dataset and no other site can
// frame the viewer; `npm start` does not serve the benchmark and test pages at all, and the
// benchmark page, served to the tests, opens datasets through the one loader. The dataset here
// is on another site and its buildings.x3d holds an Inline whose onload x3dom would compile.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { REPOSITORY } from '../helpers/sharedData.js';
import { browserSkip, launchBrowser, serve } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { temporaryFolder } from '../helpers/temporary.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';
import { trustDatasetOrigins } from '../../tools/support/chromium.js';

const INNER = `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Interchange" version="3.3"><Scene><Shape><Box size="2 2 2"></Box></Shape></Scene></X3D>`;
const BUILDINGS = `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Interchange" version="3.3"><Scene>
<Inline url="inner.x3d" onload="window.__pwned=location.origin"></Inline>
<Shape><Box size="4 4 4"></Box></Shape>
</Scene></X3D>`;

const LEAKS = (origin) => `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Interchange" version="3.3"><Scene>
<Inline url='"${origin}/leak.x3d"'></Inline>
<Shape><Appearance><ImageTexture url='"${origin}/leak.png"'></ImageTexture></Appearance>
<Box size="4 4 4"></Box></Shape>
</Scene></X3D>`;

/** The status and headers of a raw GET of `target` (not normalised as a URL would be). */
function get(origin, target) {
  const { hostname, port } = new URL(origin);
  return new Promise((resolve, reject) => {
    const request = http.request({ hostname, port, path: target, method: 'GET' }, (response) => {
      response.resume();
      response.on('end', () => resolve({ status: response.statusCode, headers: response.headers }));
    });
    request.on('error', reject);
    request.end();
  });
}

/** Resolves once `page` has fetched the dataset's inner.x3d (the Inline's scene). */
const innerFetched = (page) =>
  page.waitForResponse((response) => response.url().endsWith('/inner.x3d'), { timeout: 60000 });

const pause = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

test(
  'the pages served run no script of a dataset',
  { skip: browserSkip, timeout: 300000 },
  async (t) => {
    const folder = temporaryFolder();
    const variant = smallDatasetVariants(folder);
    variant('onload', (d) => (d.buildings = 'buildings.x3d'), {
      'buildings.x3d': BUILDINGS,
      'inner.x3d': INNER,
    });
    const data = await serve({ '/': folder });
    // a dataset of the page's own site whose buildings name files of a third site
    const elsewhere = await serve({ '/': folder });
    const local = path.join(REPOSITORY, `public/datasets/.served-${process.pid}`);
    fs.rmSync(local, { recursive: true, force: true });
    fs.mkdirSync(local, { recursive: true });
    process.on('exit', () => fs.rmSync(local, { recursive: true, force: true }));
    smallDatasetVariants(local)('leaks', (d) => (d.buildings = 'buildings.x3d'), {
      'buildings.x3d': LEAKS(elsewhere.origin),
    });
    // the server as npm start runs it, and as the tests and benches run it
    const started = await startVite({ testPages: false });
    const tests = await startVite();
    const browser = await launchBrowser();
    const dataset = encodeURIComponent(`${data.origin}/onload/`);
    try {
      await t.test(
        'npm start serves no benchmark or test page, however the path is spelled',
        async () => {
          for (const target of [
            '/tools/bench/render.html',
            '/test/browser/pages/analytic.html',
            '/%74ools/bench/render.html',
            '//tools/bench/render.html',
            '/src/../tools/bench/render.html',
            '/./test/browser/pages/analytic.html',
          ])
            assert.equal((await get(started.origin, target)).status, 404, target);
          assert.equal((await get(tests.origin, '/tools/bench/render.html')).status, 200);
        },
      );

      await t.test(
        'every response carries the policy with frame-ancestors, as a header',
        async () => {
          for (const target of [
            '/',
            '/slices.html',
            '/hybrid.html',
            '/figure2/index.html',
            '/src/canyon.js',
          ]) {
            const { status, headers } = await get(started.origin, target);
            assert.equal(status, 200, target);
            assert.match(
              headers['content-security-policy'] ?? '',
              /script-src 'self';.*frame-ancestors 'self'/,
              target,
            );
            assert.equal(headers['x-frame-options'], 'SAMEORIGIN', target);
          }
        },
      );

      await t.test(
        'the viewer, opened on the dataset and told yes, runs none of its script',
        async () => {
          const page = await browser.newPage();
          const inner = innerFetched(page);
          await page.goto(`${started.origin}/?dataset=${dataset}`);
          await page.waitForSelector('#banner .confirm-origin button', { timeout: 60000 });
          await page.evaluate(() =>
            [...document.querySelectorAll('.confirm-origin button')]
              .find((b) => b.textContent === 'Open it')
              .click(),
          );
          await page.waitForFunction(
            () => (window.canyonViewer?.volume?.drawStats?.draws ?? 0) > 1,
            {
              timeout: 120000,
            },
          );
          // the Inline is fetched and loaded while its onload is refused
          await inner;
          await pause(1000);
          assert.equal(await page.evaluate(() => window.__pwned), undefined);
          await page.close();
        },
      );

      await t.test('the slice view opens a dataset of another site that allows it', async () => {
        const page = await browser.newPage();
        const errors = [];
        page.on('pageerror', (error) => errors.push(error.message));
        await page.goto(`${started.origin}/slices.html?dataset=${dataset}`);
        await page.waitForSelector('#banner .confirm-origin button', { timeout: 60000 });
        await page.evaluate(() =>
          [...document.querySelectorAll('.confirm-origin button')]
            .find((b) => b.textContent === 'Open it')
            .click(),
        );
        await page.waitForFunction(() => document.getElementById('legend-low').textContent, {
          timeout: 60000,
        });
        const seen = await page.evaluate(() => {
          const canvas = document.getElementById('slice');
          const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
          return {
            banner: document.getElementById('banner').textContent,
            painted: data.some((value, n) => n % 4 === 3 && value > 0),
          };
        });
        assert.deepEqual(errors, []);
        assert.equal(seen.banner.includes('Cannot load'), false, seen.banner);
        assert.equal(seen.painted, true, 'the slice is drawn');
        await page.close();
      });

      await t.test(
        "a dataset's buildings.x3d fetches nothing from a site the page was not told of",
        async () => {
          const page = await browser.newPage();
          await page.goto(`${started.origin}/?dataset=datasets/${path.basename(local)}/leaks/`);
          await page.waitForFunction(
            () => (window.canyonViewer?.volume?.drawStats?.draws ?? 0) > 1,
            {
              timeout: 120000,
            },
          );
          await pause(2000);
          assert.deepEqual(
            elsewhere.requests.filter((url) => url.includes('leak')),
            [],
          );
          await page.close();
        },
      );

      await t.test(
        'the benchmark page opens it through the one loader, and runs none of its script',
        async () => {
          const page = await browser.newPage();
          // without the automation's trust, the page asks first
          await page.goto(`${tests.origin}/tools/bench/render.html?dataset=${dataset}&w=200&h=150`);
          await page.waitForSelector('#banner .confirm-origin', { timeout: 60000 });
          assert.equal(await page.evaluate(() => document.querySelector('x3d')), null);
          await trustDatasetOrigins(page, [data.origin]);
          await page.goto(`${tests.origin}/tools/bench/render.html?dataset=${dataset}&w=200&h=150`);
          const inner = innerFetched(page);
          await page.waitForFunction('window.ready === true', { timeout: 120000 });
          await inner;
          await pause(1000);
          assert.equal(await page.evaluate(() => window.__pwned), undefined);
          await page.close();
        },
      );

      await t.test('another site cannot frame the viewer', async () => {
        const framing = await serve({
          '/': folder,
        });
        const page = await browser.newPage();
        await page.goto(`${framing.origin}/onload/dataset.json`);
        await page.evaluate((src) => {
          document.body.innerHTML = '';
          const frame = document.createElement('iframe');
          frame.src = src;
          document.body.appendChild(frame);
        }, `${started.origin}/?dataset=${dataset}`);
        await pause(3000);
        const inner = page.frames().find((frame) => frame !== page.mainFrame());
        const banner = await inner
          ?.evaluate(() => document.getElementById('banner')?.outerHTML ?? null)
          .catch(() => null);
        assert.equal(banner ?? null, null, 'the framed viewer was blocked');
        await page.close();
        await framing.close();
      });
    } finally {
      await browser.close();
      await data.close();
      await elsewhere.close();
      await started.close();
      await tests.close();
    }
  },
);
