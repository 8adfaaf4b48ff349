// A store streamed brick by brick (src/render/bricks/) draws what the PNG atlases of the same data
// draw: with buildings across the bricks' faces (the rays stop at them; the hybrid building test
// on bricked data), with missing voxels at the faces masked (none bleeds), and with two frames
// blended; the coarsest level draws first while the finer bricks load (held back here), and a
// small GPU budget draws coarser bricks and says so. The grid is 150 × 140 × 70 cells in bricks of
// 64 (test/helpers/brickedDataset.js).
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
  viewerPicture,
} from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { brickedDatasets } from '../helpers/brickedDataset.js';
import { defaultPoints } from '../../src/shared/transferPoints.js';
import { encodePoints } from '../../src/app/addressKeys.js';

// under public/datasets (git-ignored), so that the dev server serves it from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.bricks-${process.pid}`);
// the pictures may differ in at most one pixel in a thousand (by more than 2 in a channel)
const SAME = (picture) => picture.data.length / 4 / 1000;

test('a store streamed in bricks', { skip: browserSkip, timeout: 600000 }, async (t) => {
  fs.rmSync(folder, { recursive: true, force: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  brickedDatasets(folder);
  const vite = await startVite();
  const browser = await launchBrowser();
  // the editor's fixed function in the address: these compare the sources' pictures, and the
  // first function chosen from a frame's codes would wait for the bricks a test holds back
  const address = (name) =>
    `${vite.origin}/?dataset=datasets/${path.basename(folder)}/${name}/&hide=wind&tf=${encodePoints(defaultPoints())}`;
  const pictures = new Map();
  /** The picture of a dataset once drawn whole (PNG) or with every brick in (store). */
  const picture = async (name, change = null) => {
    const key = `${name}|${change}`;
    if (!pictures.has(key)) pictures.set(key, await drawnPicture(name, change));
    return pictures.get(key);
  };
  const drawnPicture = async (name, change) => {
    const { page, errors } = await openViewer(browser, address(name));
    if (change) await page.evaluate(change);
    if (name.startsWith('store')) await bricksComplete(page);
    const shot = await viewerPicture(page);
    if (name.startsWith('store')) await bricksComplete(page);
    assert.deepEqual(errors, []);
    await page.close();
    return shot;
  };
  try {
    await t.test('buildings across brick faces hide the volume as on the atlases', async () => {
      const expected = await picture('png');
      const actual = await picture('store');
      const differing = differingPixels(actual, expected);
      assert.ok(differing <= SAME(actual), `${differing} pixels differ from the atlases'`);
    });

    await t.test('missing voxels at brick faces are masked as on the atlases', async () => {
      const expected = await picture('png-masked');
      const actual = await picture('store-masked');
      const differing = differingPixels(actual, expected);
      assert.ok(differing <= SAME(actual), `${differing} pixels differ from the atlases'`);
    });

    await t.test('two frames blend across bricks as on the atlases', async () => {
      const blend = () => window.canyonViewer.volume.setFrame(0, 0.5);
      const expected = await picture('png', blend);
      const actual = await picture('store', blend);
      const differing = differingPixels(actual, expected);
      assert.ok(differing <= SAME(actual), `${differing} pixels differ from the atlases'`);
      const unblended = await picture('png');
      assert.ok(differingPixels(unblended, expected) > SAME(actual), 'the blend shows');
    });

    await t.test('the coarsest level draws first, then the bricks refine', async () => {
      const page = await browser.newPage();
      await page.setViewport({ width: 1200, height: 800 });
      await page.setRequestInterception(true);
      // the finer levels' bricks are held back until the coarse picture is taken
      const held = [];
      let holding = true;
      page.on('request', (request) => {
        if (holding && /store\.zarr\/[01]\/temperature\/c\//.test(request.url()))
          held.push(request);
        else request.continue();
      });
      await page.goto(address('store'));
      await page.waitForFunction(() => window.canyonViewer?.volume?.drawStats?.detail?.bricks, {
        timeout: 120000,
      });
      const coarse = await page.evaluate(() => {
        const detail = window.canyonViewer.volume.drawStats?.detail;
        const line = document.querySelector('.canyon-bricks div');
        return { levels: detail.levels, complete: detail.bricks.complete, shown: !line.hidden };
      });
      assert.deepEqual(coarse, { levels: [2, 2], complete: false, shown: true });
      const first = await viewerPicture(page);
      holding = false;
      for (const request of held) request.continue();
      await bricksComplete(page);
      const refined = await viewerPicture(page);
      const expected = await picture('png');
      assert.ok(differingPixels(refined, expected) <= SAME(refined), 'refined as the atlases');
      assert.ok(differingPixels(first, refined) > SAME(refined), 'the first picture is coarser');
      const hidden = await page.evaluate(() => document.querySelector('.canyon-bricks').hidden);
      assert.equal(hidden, true, 'the indicator goes once every brick is in');
      await page.close();
    });

    await t.test('hand-written markup takes a store frame as an ImageTexture3D url', async () => {
      const base = `${vite.origin}/test/browser/pages/storeMarkup.html?size=300,280,140`;
      const data = `/datasets/${path.basename(folder)}`;
      const shot = async (query) => {
        const page = await browser.newPage();
        const said = [];
        page.on(
          'console',
          (m) => m.type() === 'error' && !/404/.test(m.text()) && said.push(m.text()),
        );
        await page.goto(`${base}&${query}`);
        await page.waitForFunction('window.drawn === true', { timeout: 120000 });
        const { PNG } = await import('pngjs');
        const png = PNG.sync.read(await (await page.$('#scene canvas')).screenshot());
        await page.close();
        assert.deepEqual(said, []);
        return png;
      };
      const store = await shot(`store=${data}/store/store.zarr%23temperature/0`);
      const atlas = await shot(`atlas=${data}/png/temperature/000.png&slices=70&overX=8&overY=9`);
      assert.ok(differingPixels(store, atlas) <= SAME(store), 'the store draws as the atlas');
      const lit = store.data.filter((value, n) => n % 4 === 0 && value > 60).length;
      assert.ok(lit > 2000, `the warm air shows (${lit} pixels)`);
    });

    await t.test('the probe, plots and sections read only the chunks they cross', async () => {
      // the probe and its plots first (no section shown, which would read chunks before it)
      const look = async (name) => {
        const { page, errors } = await openViewer(browser, address(name));
        // the grid's chunks of frame 0 the page asks for (the volume's bricks come first), each
        // from the server
        if (name.startsWith('store')) await bricksComplete(page);
        await page.setCacheEnabled(false);
        const asked = new Set();
        page.on('request', (request) => {
          const chunk = /store\.zarr\/0\/temperature\/c\/0\/(.*)$/.exec(request.url());
          if (chunk) asked.add(chunk[1]);
        });
        const probed = await page.evaluate(async () => {
          const canvas = document.querySelector('#scene canvas');
          const hit = await window.canyonViewer.probe.probeAt(canvas.width / 2, canvas.height / 2);
          return { value: hit.value, voxel: hit.voxel };
        });
        const probeChunks = asked.size;
        const plotted = await page.evaluate(async () => {
          const { plots, probe } = window.canyonViewer;
          await plots.show(probe.last);
          return { series: plots.current.series, column: plots.current.columns[0] };
        });
        await page.close();
        const sections = await openViewer(browser, `${address(name)}&section=10&vsection=x:130`);
        const drawn = await sections.page.evaluate(async () => {
          const { section } = window.canyonViewer;
          await section.update();
          const digest = (image) =>
            Array.from(image.data).reduce((sum, v, n) => (sum + v * (n % 977)) % 1e9, 0);
          return { horizontal: digest(section.image), vertical: digest(section.vertical) };
        });
        assert.deepEqual([...errors, ...sections.errors], []);
        await sections.page.close();
        return { probed, seen: { ...plotted, ...drawn }, probeChunks };
      };
      const whole = await look('png');
      const chunked = await look('store&canyon-chunked-reads');
      assert.deepEqual([chunked.probed, chunked.seen], [whole.probed, whole.seen]);
      assert.ok(Number.isFinite(whole.probed.value), JSON.stringify(whole.probed));
      // the probe's ray crossed a few of the 18 bricks, read again for the tools (the
      // renderer's are its own): not the whole frame
      assert.ok(
        chunked.probeChunks > 0 && chunked.probeChunks < 18,
        `${chunked.probeChunks} chunks read for a probe`,
      );
    });

    await t.test('the next frame’s bricks are read ahead, so playing fetches nothing', async () => {
      const { page, errors } = await openViewer(browser, address('store'));
      await bricksComplete(page);
      // every brick frame 0 needs, decoded for frame 1 too
      await page.waitForFunction(
        async () => {
          const renderer = document.getElementById('scene').runtime.canvas.gl.canyon;
          const [stream] = await Promise.all([...renderer.textures.streams.values()]);
          const { needed } = stream.selections.get(0).selection;
          const decoded = needed.every(({ level, b }) =>
            stream.cache.has(`1/${level}/${b.join()}`),
          );
          return decoded && Boolean(stream.ranges.get(1)?.ready);
        },
        { timeout: 60000 },
      );
      const fetched = [];
      page.on(
        'request',
        (request) => /\/c\/1\//.test(request.url()) && fetched.push(request.url()),
      );
      await page.evaluate(() => window.canyonViewer.volume.setFrame(1, 0));
      await page.waitForFunction(
        () =>
          window.canyonViewer.volume.drawStats?.detail?.bricks?.complete &&
          window.canyonViewer.volume.describeVolume().frame === 1,
        { timeout: 60000 },
      );
      await bricksComplete(page);
      assert.deepEqual(fetched, [], 'frame 1 came from what was read ahead');
      assert.deepEqual(errors, []);
      await page.close();
    });

    await t.test('a small GPU budget draws coarser bricks, and says so', async () => {
      const { page, errors } = await openViewer(browser, address('store'));
      await bricksComplete(page);
      await page.evaluate(() => document.getElementById('volume').setAttribute('gpuBudget', '2'));
      await page.waitForFunction(
        () => window.canyonViewer.volume.drawStats?.detail?.bricks?.gpuBytes <= 2 * 2 ** 20,
        { timeout: 60000 },
      );
      await bricksComplete(page);
      const detail = await page.evaluate(() => {
        window.canyonViewer.detail.update();
        const { levels, bricks } = window.canyonViewer.volume.drawStats.detail;
        return {
          levels,
          limited: bricks.limited,
          text: document.getElementById('detail').textContent,
        };
      });
      assert.deepEqual(detail, {
        levels: [2, 2],
        limited: true,
        text: 'detail: level 2 (the finest the GPU budget allows)',
      });
      assert.deepEqual(errors, []);
      await page.close();
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});
