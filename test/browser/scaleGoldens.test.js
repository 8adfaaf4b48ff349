// The scale benchmark's 1000 × 1000 × 200 store (tools/bench/scaleField.js: a district of 1 km²
// at 1 m, its street canyon, plume and building blocks; one frame, 1172 bricks of 64³ over five
// levels) in hand-written markup (test/browser/pages/storeMarkup.html), against golden images:
// first drawn from the coarsest level alone (the finer bricks held back), then refined brick by
// brick; and the refined picture equal, within the golden budget, to the grid read whole as one
// texture (the picture the PNG atlases would give on a GPU whose textures are large enough for
// its 14000 × 15000 atlas; SwiftShader's stop at 8192).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { assertGolden, assertWithinBudget } from '../helpers/golden.js';
import { writeScaleDataset } from '../../tools/bench/scaleStore.js';

// under public/datasets (git-ignored), so that the dev server serves it from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.scale-${process.pid}`);

test(
  '1000 × 1000 × 200 in bricks: coarse first, then refined as the whole grid',
  { skip: browserSkip, timeout: 900000 },
  async (t) => {
    process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
    await writeScaleDataset(folder, { dimensions: [1000, 1000, 200], frames: 1, png: false });
    const vite = await startVite();
    const browser = await launchBrowser();
    const version = await browser.version();
    const store = `/datasets/${path.basename(folder)}/store.zarr%23temperature/0`;
    const page = `${vite.origin}/test/browser/pages/storeMarkup.html?store=${store}&size=1000,1000,100&from=60&budget=1024`;
    /** The page's picture once `ready` holds, with `held` chunk requests held back until then. */
    const shot = async (query, { held = null } = {}) => {
      const tab = await browser.newPage();
      const said = [];
      tab.on(
        'console',
        (m) => m.type() === 'error' && !/404/.test(m.text()) && said.push(m.text()),
      );
      const waiting = [];
      if (held) {
        await tab.setRequestInterception(true);
        tab.on('request', (request) =>
          held.test(request.url()) ? waiting.push(request) : request.continue(),
        );
      }
      await tab.goto(`${page}${query}`);
      const ready = held
        ? () => document.getElementById('volume')._x3domNode?.drawStats?.detail?.bricks
        : 'window.drawn === true';
      await tab.waitForFunction(ready, { timeout: 300000 });
      // the indicator's line is read, then put aside: the golden is the scene's
      const { detail, indicator } = await tab.evaluate(() => {
        const box = document.querySelector('.canyon-bricks');
        const text = box && !box.hidden ? box.textContent : null;
        if (box) box.style.visibility = 'hidden';
        const node = document.getElementById('volume')._x3domNode;
        return { detail: node.drawStats?.detail, indicator: text };
      });
      const picture = PNG.sync.read(await (await tab.$('#scene canvas')).screenshot());
      for (const request of waiting) request.continue();
      await tab.close();
      assert.deepEqual(said, []);
      return { picture, detail, indicator };
    };
    let refined = null;
    try {
      await t.test('coarse first: the coarsest level alone', async () => {
        // every level's chunks but the coarsest (4) wait
        const { picture, detail, indicator } = await shot('', {
          held: /store\.zarr\/[0-3]\/temperature\/c\//,
        });
        assert.deepEqual(detail.levels, [4, 4]);
        assert.match(indicator, /^bricks: 1 resident, \d+ loading · level 4 · \d+ MB$/);
        assert.equal(detail.bricks.complete, false);
        assertGolden('scale-coarse', picture, version);
      });
      await t.test('refined: every brick in view at the level it needs', async () => {
        const { picture, detail, indicator } = await shot('');
        assert.equal(detail.bricks.complete, true);
        assert.equal(indicator, null, 'the indicator goes once every brick is in');
        assert.equal(detail.levels[1], 0, 'the nearest bricks at full resolution');
        assertGolden('scale-refined', picture, version);
        refined = picture;
      });
      await t.test('the refined picture is the whole grid’s, within the budget', async () => {
        const { picture, detail } = await shot('&canyon-whole-store');
        assert.deepEqual(detail, { level: 0, finest: 0 });
        assert.ok(refined, 'the refined picture was drawn');
        assertWithinBudget('scale-refined-whole', picture, refined, version);
      });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
