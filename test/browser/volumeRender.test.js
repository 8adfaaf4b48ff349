// Analytic render tests of the whole pipeline (x3dom + Canyon's nodes + the hybrid renderer) in
// headless Chromium on SwiftShader: small scenes whose pixels have exact expected colours.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { writePng } from '../../tools/io/pngFile.js';
import {
  ALPHA,
  TABLE,
  ANALYTIC_OUTPUT as output,
  atlas,
  centrePixel,
  near,
} from '../helpers/analyticPage.js';

test('analytic volume renders', { skip: browserSkip }, async (t) => {
  const vite = await startVite();
  const browser = await launchBrowser();
  try {
    const constant = atlas('constant', () => 200);
    await t.test(
      'a constant volume gives 1 - (1 - a)^L over the path of L = 8 voxels',
      async () => {
        const { centre, corner } = await centrePixel(browser, vite.origin, { atlas: constant });
        near(centre, [255 * (1 - (1 - ALPHA) ** 8), 0, 0], 'centre');
        near(corner, [0, 0, 0], 'outside the box');
      },
    );

    await t.test('the result does not depend on the sample distance', async () => {
      // 0.3 and 3 leave a partial last step (8 voxels = 26 × 0.3 + 0.2)
      for (const sd of ['0.25', '0.3', '1', '2', '3']) {
        const { centre } = await centrePixel(browser, vite.origin, { atlas: constant, sd });
        near(centre, [255 * (1 - (1 - ALPHA) ** 8), 0, 0], `sample distance ${sd}`);
      }
    });

    await t.test('an opaque slab in the middle shows through the front half only', async () => {
      // x3dom culls solid shapes without ever choosing the face: Canyon's passes must leave
      // the default (back faces) or solid buildings vanish from the next frame on
      let culled = null;
      const { centre, edge } = await centrePixel(
        browser,
        vite.origin,
        { atlas: constant, box: '1' },
        async (page) => {
          culled = await page.evaluate(() => {
            const gl = document.getElementById('scene').runtime.canvas.gl.ctx3d;
            return gl.getParameter(gl.CULL_FACE_MODE) === gl.BACK ? 'back' : 'front';
          });
        },
      );
      assert.equal(culled, 'back');
      const front = 1 - (1 - ALPHA) ** 4;
      near(centre, [255 * front, 255 * (1 - front), 0], 'the slab behind 4 voxels');
      near(edge, [255 * (1 - (1 - ALPHA) ** 8), 0, 0], 'beside the slab, the whole ray');
    });

    await t.test(
      'missing voxels contribute nothing and never bleed into their neighbours',
      async () => {
        const halfMissing = atlas('half-missing', (i, j, k) => (k >= 4 ? 0 : 200));
        const { centre } = await centrePixel(browser, vite.origin, { atlas: halfMissing });
        // interpolating 200 with 0 would give codes < 150, which are blue: none may show
        near(centre, [255 * (1 - (1 - ALPHA) ** 4), 0, 0], 'four valid voxels');
      },
    );

    await t.test(
      'missing voxels hidden by geometry (missing="occluded"): the same colour, nothing bleeds',
      async () => {
        // the lower half missing, the slab's top on it: a building standing in the mask
        const lowerMissing = atlas('lower-missing', (i, j, k) => (k < 4 ? 0 : 180));
        const front = 1 - (1 - ALPHA) ** 4;
        for (const missing of ['mask', 'occluded']) {
          const { centre } = await centrePixel(browser, vite.origin, {
            atlas: lowerMissing,
            box: '1',
            missing,
          });
          // a missing voxel read as 0 beside the slab would be blue (codes < 150)
          near(centre, [255 * front, 255 * (1 - front), 0], `missing="${missing}"`);
        }
      },
    );

    await t.test('uneven levels put each slice at its height', async () => {
      // slices 0..6 (blue) squeezed into the bottom sixth of the box, slice 7 (red) filling the
      // rest: above the slab at mid-height the ray meets red only; evenly spaced, mostly blue
      const layered = atlas('layered', (i, j, k) => (k === 7 ? 200 : 100));
      // faces 0, 0.05 … 0.35 and the top at 2, the box's height
      const c7 = (0.35 + 2) / 2;
      const levels = [...Array.from({ length: 7 }, (_, k) => 0.025 + 0.05 * k), c7].join(' ');
      const front = 1 - (1 - ALPHA) ** 4;
      const uneven = await centrePixel(browser, vite.origin, { atlas: layered, box: '1', levels });
      near(uneven.centre, [255 * front, 255 * (1 - front), 0], 'the top slice over the slab');
      const even = await centrePixel(browser, vite.origin, { atlas: layered, box: '1' });
      assert.ok(even.centre[2] > 40, `evenly spaced, the slab is veiled in blue: ${even.centre}`);
      const page = await browser.newPage();
      await page.goto(
        `${vite.origin}/test/browser/pages/analytic.html?${new URLSearchParams({ table: JSON.stringify(TABLE), atlas: layered, levels: '0.5 1' })}`,
      );
      await page.waitForSelector('.canyon-errors', { timeout: 60000 });
      const message = await page.evaluate(
        () => document.querySelector('.canyon-errors').textContent,
      );
      await page.close();
      assert.match(message, /levels must be 8 increasing heights .* not 2/);
    });

    await t.test(
      'projections: the maximum, minimum and average along the ray, stopped by geometry',
      async () => {
        // codes rising with height, 50 at the bottom slice to 190 at the top
        const ramp = atlas('ramp', (i, j, k) => 50 + 20 * k);
        const grey = (value) => [value, value, value];
        const shot = (query) =>
          centrePixel(browser, vite.origin, { atlas: ramp, style: 'projection', ...query });
        near((await shot({ type: 'MAX' })).centre, grey(190), 'MAX');
        near((await shot({ type: 'MIN' })).centre, grey(50), 'MIN');
        // the mean of the ramp over the box, its clamped ends included
        near((await shot({ type: 'AVERAGE' })).centre, grey(120), 'AVERAGE');
        // the slab at mid-height ends the ray: its minimum is the value of its last sample, at
        // the middle of the last half-voxel step above the slab (4.25 voxels up: 50 + 20 × 3.75),
        // and the slab is hidden
        const slab = await shot({ type: 'MIN', box: '1' });
        near(slab.centre, grey(125), 'MIN down to the slab');
        near(slab.edge, grey(50), 'MIN beside the slab, the whole ray');
        near(slab.corner, [0, 0, 0], 'outside the box');
      },
    );

    await t.test('two volumes, one behind the other, composite in depth order', async () => {
      const { centre } = await centrePixel(browser, vite.origin, { atlas: constant, second: '1' });
      near(centre, [255 * (1 - (1 - ALPHA) ** 16), 0, 0], 'both paths of 8 voxels');
    });

    await t.test(
      'a lost WebGL context is restored: the volume and the geometry draw again',
      async () => {
        const before = await centrePixel(browser, vite.origin, { atlas: constant, box: '1' });
        const after = await centrePixel(
          browser,
          vite.origin,
          { atlas: constant, box: '1' },
          async (page) => {
            await page.evaluate(() => {
              const canvas = document.querySelector('canvas');
              window.contextEvents = [];
              for (const kind of ['webglcontextlost', 'webglcontextrestored'])
                canvas.addEventListener(kind, () => window.contextEvents.push(kind));
              window.loseContext = canvas.getContext('webgl2').getExtension('WEBGL_lose_context');
              window.loseContext.loseContext();
            });
            await page.waitForFunction('window.contextEvents.length === 1', { timeout: 10000 });
            const count = await page.evaluate(() => {
              window.loseContext.restoreContext();
              return document.getElementById('volume')._x3domNode.drawStats?.draws;
            });
            await page.waitForFunction('window.contextEvents.length === 2', { timeout: 10000 });
            // the next frames rebuild everything; the volume is drawn again
            const drawn = await page
              .waitForFunction(
                (before) => {
                  const volume = document.getElementById('volume')._x3domNode;
                  volume._nameSpace.doc.needRender = true;
                  return volume.drawStats?.draws > before;
                },
                { timeout: 10000, polling: 100 },
                count,
              )
              .then(() => true);
            assert.ok(drawn, 'the volume is drawn after the context came back');
            await page.evaluate(
              () =>
                new Promise((resolve) =>
                  requestAnimationFrame(() => requestAnimationFrame(resolve)),
                ),
            );
          },
        );
        near(after.centre, before.centre, 'the slab behind the front half, as before');
        near(after.edge, before.edge, 'the volume beside it, as before');
      },
    );

    await t.test('without WebGL the page says so instead of showing a blank canvas', async () => {
      const page = await browser.newPage();
      await page.evaluateOnNewDocument(() => {
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
          return /webgl/i.test(kind) ? null : getContext.call(this, kind, ...rest);
        };
      });
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      const parameters = new URLSearchParams({ table: JSON.stringify(TABLE), atlas: constant });
      await page.goto(`${vite.origin}/test/browser/pages/analytic.html?${parameters}`);
      await page.waitForSelector('.canyon-errors', { timeout: 30000 });
      const banner = await page.evaluate(
        () => document.querySelector('.canyon-errors').textContent,
      );
      await page.close();
      assert.match(banner, /WebGL is not available in this browser/);
      assert.deepEqual(errors, []);
    });

    await t.test('two frames blend in the shader by the blend weight', async () => {
      // red everywhere, opacity growing with the code: alpha = code / 4 (bytes)
      const table = Array.from({ length: 256 }, (_, code) => [
        255,
        0,
        0,
        Math.floor(code / 4),
      ]).flat();
      const low = atlas('constant-120', () => 120);
      const high = atlas('constant-200', () => 200);
      const { centre } = await centrePixel(browser, vite.origin, {
        atlas: low,
        next: high,
        blend: '0.5',
        table: JSON.stringify(table),
      });
      near(centre, [255 * (1 - (1 - 40 / 255) ** 8), 0, 0], 'half way between codes 120 and 200');
    });

    await t.test(
      'an atlas of fractional tiles (35 px over 4 tiles), not resized, samples right',
      async () => {
        fs.mkdirSync(output, { recursive: true });
        writePng(path.join(output, 'fractional.png'), new Uint8Array(35 * 18).fill(200), 35, 18, 1);
        const { centre } = await centrePixel(browser, vite.origin, {
          atlas: '/test/output/analytic/fractional.png',
        });
        near(centre, [255 * (1 - (1 - ALPHA) ** 8), 0, 0], 'centre');
      },
    );

    await t.test(
      'an atlas whose slices do not fit its tiles is refused with a message',
      async () => {
        const page = await browser.newPage();
        await page.setViewport({ width: 64, height: 64 });
        const parameters = new URLSearchParams({
          table: JSON.stringify(TABLE),
          atlas: constant,
          slices: '9',
        });
        await page.goto(`${vite.origin}/test/browser/pages/analytic.html?${parameters}`);
        await page.waitForFunction('window.drawn === true', { timeout: 60000 });
        const banner = await page.evaluate(
          () => document.querySelector('.canyon-errors')?.textContent ?? '',
        );
        await page.close();
        assert.match(banner, /constant\.png: 9 slices do not fit in 4 × 2 tiles/);
      },
    );

    await t.test('an unknown missing= value is reported, and the volume is masked', async () => {
      const page = await browser.newPage();
      await page.setViewport({ width: 64, height: 64 });
      const parameters = new URLSearchParams({
        table: JSON.stringify(TABLE),
        atlas: constant,
        missing: 'hidden',
      });
      await page.goto(`${vite.origin}/test/browser/pages/analytic.html?${parameters}`);
      await page.waitForFunction('window.drawn === true', { timeout: 60000 });
      const { banner, drawn } = await page.evaluate(() => ({
        banner: document.querySelector('.canyon-errors')?.textContent ?? '',
        drawn: document.getElementById('volume')._x3domNode.drawStats?.draws ?? 0,
      }));
      await page.close();
      assert.match(banner, /missing="hidden" is neither "mask" nor "occluded"/);
      assert.ok(drawn > 0, 'the volume is still drawn');
    });

    await t.test(
      'an atlas that fails to load is reported, and the rest of the scene still renders',
      async () => {
        const page = await browser.newPage();
        const messages = [];
        page.on(
          'console',
          (message) => message.type() === 'error' && messages.push(message.text()),
        );
        await page.setViewport({ width: 64, height: 64 });
        const parameters = new URLSearchParams({
          table: JSON.stringify(TABLE),
          atlas: '/test/output/analytic/absent.png',
          box: '1',
        });
        await page.goto(`${vite.origin}/test/browser/pages/analytic.html?${parameters}`);
        await page.waitForFunction('window.drawn === true', { timeout: 60000 });
        await page.evaluate(
          () =>
            new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
        );
        const banner = await page.evaluate(() => {
          const box = document.querySelector('.canyon-errors');
          const text = box?.textContent ?? '';
          // out of the way of the pixel under it
          if (box) box.style.display = 'none';
          return text;
        });
        const shotPng = PNG.sync.read(
          await page.screenshot({ clip: { x: 0, y: 0, width: 64, height: 64 } }),
        );
        await page.close();
        // a static server answers 404; Vite's development server answers with its page instead
        assert.match(
          banner,
          /the atlas .*absent\.png (is not an image the browser can decode|\(HTTP 404\))/,
        );
        assert.ok(
          messages.some((text) => /Canyon: .*the atlas .*absent\.png/.test(text)),
          'and in the console, with the URL',
        );
        near(
          Array.from(shotPng.data.subarray(4 * (32 * 64 + 32), 4 * (32 * 64 + 32) + 3)),
          [0, 255, 0],
          'the slab still shows',
        );
      },
    );
  } finally {
    await browser.close();
    await vite.close();
  }
});
