// The viewer page driven as a user drives it, in headless Chromium: sliders dragged with the
// mouse, buttons clicked, a preset file chosen, the address shared; each change must show in the
// render (or in the state it promises), and a broken dataset address must say so.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import pixelmatch from 'pixelmatch';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { regionMean, regionShare } from '../helpers/regions.js';
import { makeSample } from '../../tools/sample.js';
import { defaultPoints } from '../../src/shared/transferPoints.js';
import { encodePoints } from '../../src/app/addressKeys.js';

// the controls are driven from the editor's fixed default function, which draws the whole air
// translucent (the first function a dataset opens with is chosen from its values, and is
// tested in defaultViews.test.js)
const DENSE = `tf=${encodePoints(defaultPoints())}`;

const output = path.join(REPOSITORY, 'test/output/app');
const sample = path.join(REPOSITORY, 'public/datasets/sample/dataset.json');
const SIZE = { width: 1400, height: 860 };

async function openViewer(browser, url) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.setViewport(SIZE);
  await page.goto(url);
  await page.waitForFunction(
    () =>
      (window.canyonViewer?.volume?.drawStats?.draws ?? 0) > 1 &&
      document.getElementById('frames-progress').textContent.includes('loaded'),
    { timeout: 90000 },
  );
  await linesReady(page);
  return { page, errors };
}

/** Waits until the wind's streamlines (when shown) are those of the current frame. */
async function linesReady(page) {
  await page.waitForFunction(
    () => {
      const wind = document.getElementById('wind');
      if (!wind || wind.getAttribute('render') === 'false') return true;
      const node = wind._x3domNode;
      return node.streamlines?.url === node.describeVolume().url;
    },
    { timeout: 60000 },
  );
}

/** The 3D view as a PNG, after the frames that show the latest change. */
async function view(page, name) {
  await linesReady(page);
  await page.evaluate(async () => {
    const drawn = window.canyonViewer.volume.drawStats?.draws;
    window.canyonViewer.volume._nameSpace.doc.needRender = true;
    for (let n = 0; n < 100 && window.canyonViewer.volume.drawStats?.draws === drawn; n++)
      await new Promise((resolve) => requestAnimationFrame(resolve));
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  });
  const box = await (await page.$('#view')).boundingBox();
  const file = path.join(output, `${name}.png`);
  // the view alone: the colour bars over it follow their layers (legends.test.js)
  await page.evaluate(() => (document.getElementById('legend-box').style.visibility = 'hidden'));
  await page.screenshot({ path: file, clip: box });
  await page.evaluate(() => (document.getElementById('legend-box').style.visibility = ''));
  return PNG.sync.read(fs.readFileSync(file));
}

/** Mean absolute difference per pixel (sum over R, G, B; 0..765) between two renders. */
function meanChange(a, b) {
  let sum = 0;
  for (let p = 0; p < a.data.length; p += 4)
    for (let c = 0; c < 3; c++) sum += Math.abs(a.data[p + c] - b.data[p + c]);
  return sum / (a.width * a.height);
}

/** Share of pixels that differ (pixelmatch, threshold 0.1) between two renders. */
function difference(a, b) {
  return (
    pixelmatch(a.data, b.data, null, a.width, a.height, { threshold: 0.1 }) / (a.width * a.height)
  );
}

/**
 * Named regions of the 3D view, [x0, y0, x1, y1] in pixels of the 812 × 791 view they were read
 * from (test/output/app/opened.png, window-narrowed.png, opacity-0.png, top.png), scaled to the
 * view's size; none under the legend.
 */
const REGIONS = {
  // the air over open ground at the district's left corner, in front of it and at its right,
  // in the home view
  leftAir: [60, 440, 130, 480],
  frontAir: [430, 600, 500, 640],
  rightAir: [660, 330, 710, 360],
  // sky in the home view at the top left and the bottom right, the district's corners from the top
  topLeft: [70, 60, 200, 120],
  bottomRight: [670, 600, 740, 680],
  // beside the district, from the top
  leftMargin: [0, 0, 40, 680],
  rightMargin: [780, 0, 812, 680],
};

/** The region `name` of a render, in its pixels. */
function region(png, name) {
  const [x0, y0, x1, y1] = REGIONS[name];
  const [sx, sy] = [png.width / 812, png.height / 791];
  return [x0 * sx, y0 * sy, x1 * sx, y1 * sy].map(Math.round);
}

/** The share of region `name` of a render that is the view's background (its corner's colour). */
function backgroundShare(png, name) {
  const corner = png.data.subarray(0, 3);
  const background = (rgb) =>
    rgb.reduce((sum, value, c) => sum + Math.abs(value - corner[c]), 0) <= 6;
  return regionShare(png, region(png, name), background);
}

/** The mean brightness (R + G + B, 0..765) of region `name` of a render. */
const brightness = (png, name) => regionMean(png, region(png, name)).reduce((a, b) => a + b);

/** Drags a jQuery UI handle by (dx, dy) pixels with the mouse. */
async function drag(page, selector, dx, dy) {
  const handle = await page.$(selector);
  assert.ok(handle, `no ${selector} in the page`);
  const box = await handle.boundingBox();
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 4 });
  await page.mouse.move(x + dx, y + dy, { steps: 4 });
  await page.mouse.up();
}

test('the viewer, driven through its controls', { skip: browserSkip }, async (t) => {
  fs.mkdirSync(output, { recursive: true });
  if (!fs.existsSync(sample)) await makeSample({ quiet: true });
  const vite = await startVite();
  const browser = await launchBrowser();
  try {
    const { page, errors } = await openViewer(browser, `${vite.origin}/?${DENSE}`);
    const first = await view(page, 'opened');

    await t.test('it opens the sample district, with the histogram behind the editor', async () => {
      const facts = await page.evaluate(() => ({
        name: document.getElementById('dataset-name').textContent,
        histogram: Array.from(window.canyonViewer.editor.counts ?? []).reduce((a, b) => a + b, 0),
        ticks: document.getElementById('legend-ticks').textContent,
        time: document.getElementById('time-label').textContent,
      }));
      assert.match(facts.name, /sample district/);
      assert.ok(facts.histogram > 1e6, 'the histogram counts the valid voxels of the frame');
      assert.match(facts.ticks, /\d+ K/, 'the legend is labelled in K');
      assert.equal(facts.time, 't = 0 s');
    });

    await t.test('narrowing the window changes the colours and the legend', async () => {
      const before = await page.evaluate(() => document.getElementById('legend-ticks').textContent);
      const track = await (await page.$('.tf-window-slider')).boundingBox();
      await drag(page, '.tf-window-slider .ui-slider-handle:first-of-type', track.width * 0.45, 0);
      const window = await page.evaluate(() => window.canyonViewer.editor.window);
      assert.ok(window[0] > 90, `the window's low end moved up: ${window}`);
      const after = await page.evaluate(() => document.getElementById('legend-ticks').textContent);
      assert.notEqual(after, before, 'the legend follows the window');
      const narrowed = await view(page, 'window-narrowed');
      // the air's codes now lie at the window's low end: its colours those of the function's
      // darker, bluer start; the air still shows over the ground, the sky stays clear
      for (const name of ['leftAir', 'frontAir']) {
        const [before, after] = [brightness(first, name), brightness(narrowed, name)];
        assert.ok(
          after < 0.9 * before,
          `${name} darkens: ${before.toFixed(1)} → ${after.toFixed(1)}`,
        );
        assert.ok(backgroundShare(narrowed, name) < 0.05, `${name}: the volume still shows`);
      }
      assert.ok(backgroundShare(narrowed, 'topLeft') > 0.99, 'the sky stays clear');
      assert.match(await page.evaluate(() => location.search), /window=/);
    });

    await t.test('a point slider sets its opacity', async () => {
      const before = await page.evaluate(() => window.canyonViewer.editor.points[12][3]);
      await drag(page, '.tf-slider[data-point="12"] .ui-slider-handle', 0, -60);
      const after = await page.evaluate(() => window.canyonViewer.editor.points[12][3]);
      assert.ok(after > before + 40, `opacity of point 12: ${before} → ${after}`);
    });

    await t.test('opacity 0 leaves only the geometry: buildings and streamlines', async () => {
      const track = await (await page.$('#opacity-slider')).boundingBox();
      await drag(page, '#opacity-slider .ui-slider-handle', -track.width, 0);
      assert.equal(await page.evaluate(() => window.canyonViewer.state.opacity), 0);
      // (the streamlines off: they graze walls, and the two paths' depth buffers settle such
      // grazing differently)
      await page.click('#layer-wind');
      const clear = await view(page, 'opacity-0');
      await page.click('#layer-temperature');
      const buildingsOnly = await view(page, 'temperature-off');
      assert.ok(
        difference(clear, buildingsOnly) < 0.001,
        'the same as with the volume switched off',
      );
      // and not the same as with the volume: where its air lay over open ground, the background
      for (const name of ['leftAir', 'rightAir']) {
        assert.ok(backgroundShare(first, name) < 0.05, `${name}: the volume's air, opened`);
        assert.ok(backgroundShare(clear, name) > 0.95, `${name}: the background, at opacity 0`);
      }
      await page.click('#layer-temperature');
      await page.click('#layer-wind');
      await drag(page, '#opacity-slider .ui-slider-handle', track.width * 0.3, 0);
    });

    await t.test('the time slider changes the frame; play runs and pauses', async () => {
      const before = await view(page, 'frame-0');
      const track = await (await page.$('.time-slider')).boundingBox();
      await drag(page, '.time-slider .ui-slider-handle', track.width, 0);
      const state = await page.evaluate(() => ({
        frame: window.canyonViewer.volume._frame,
        label: document.getElementById('time-label').textContent,
      }));
      assert.equal(state.frame, 11);
      assert.equal(state.label, 't = 5 min 30 s');
      const last = await view(page, 'frame-11');
      // the district warms over the five minutes: a small change, everywhere
      assert.ok(meanChange(before, last) > 0.2, 'the last frame looks different');
      assert.notDeepEqual(
        await page.evaluate(() => Array.from(window.canyonViewer.editor.counts)),
        await page.evaluate(() => window.canyonViewer.frames.histogram(0).then(Array.from)),
        'the histogram is of the last frame',
      );
      await page.select('#speed', '4');
      await page.click('#play');
      await new Promise((resolve) => setTimeout(resolve, 1500));
      await page.click('#play');
      const played = await page.evaluate(() => ({
        position: window.canyonViewer.time.position,
        playing: window.canyonViewer.time.playing,
      }));
      assert.equal(played.playing, false, 'paused again');
      assert.ok(
        played.position > 0 && played.position < 11,
        `played on, looping: ${played.position}`,
      );
    });

    await t.test(
      'the wind layer: streamlines for the frame shown, reseeded from the controls',
      async () => {
        const lines = () =>
          page.evaluate(() => document.getElementById('wind')._x3domNode.streamlines);
        const before = await lines();
        assert.ok(before.lines > 20, `${before.lines} lines`);
        assert.match(before.url, /wind\/\d{3}\.png$/);
        assert.match(
          await page.evaluate(() => document.getElementById('wind-status').textContent),
          /\d+ lines/,
        );
        const withLines = await view(page, 'wind-on');
        await page.click('#layer-wind');
        const withoutLines = await view(page, 'wind-off');
        assert.ok(meanChange(withLines, withoutLines) > 1, 'the lines show, and go with the layer');
        await page.waitForFunction(() => location.search.includes('hide=wind'));
        await page.click('#layer-wind');
        // fewer seeds, wider apart: fewer lines
        await page.$eval('#wind-separation', (input) => {
          input.value = '16';
          input.dispatchEvent(new Event('change'));
        });
        await page.waitForFunction(
          (count) => document.getElementById('wind')._x3domNode.streamlines?.lines < count,
          { timeout: 60000 },
          before.lines,
        );
      },
    );

    await t.test('buttons zoom, pan, look from the top and reset', async () => {
      const camera = () => page.evaluate(() => window.canyonViewer.navigation.camera());
      const distance = (c) => Math.hypot(...c.eye.map((v, i) => v - c.target[i]));
      const home = await camera();
      await page.click('[data-nav="in"]');
      const zoomed = await camera();
      assert.ok(Math.abs(distance(zoomed) - 0.8 * distance(home)) < 1, 'zoomed in by 0.8');
      await page.click('[data-nav="right"]');
      const panned = await camera();
      assert.ok(Math.hypot(...panned.target.map((v, i) => v - zoomed.target[i])) > 10, 'panned');
      await page.click('[data-nav="top"]');
      const top = await camera();
      assert.ok(top.up[2] < -0.99 && top.eye[1] > top.target[1], 'straight down, north up');
      const topView = await view(page, 'top');
      // from the top the district's square fills the view, the sky of the home view's corners
      // now its air, blue over the dark ground, and the view's sides beside it
      for (const name of ['topLeft', 'bottomRight']) {
        assert.ok(backgroundShare(first, name) > 0.95, `${name}: sky in the home view`);
        assert.ok(backgroundShare(topView, name) < 0.05, `${name}: the district, from the top`);
        const [red, green, blue] = regionMean(topView, region(topView, name));
        assert.ok(
          blue > Math.max(red, green) + 10,
          `${name}: the air's blue (${[red, green, blue].map(Math.round)})`,
        );
      }
      for (const name of ['leftMargin', 'rightMargin'])
        assert.ok(backgroundShare(topView, name) > 0.95, `${name}: beside the district`);
      await page.click('[data-nav="reset"]');
      const reset = await camera();
      assert.ok(Math.hypot(...reset.eye.map((v, i) => v - home.eye[i])) < 1, 'back home');
    });

    await t.test('a shared address reopens the same view', async () => {
      await page.click('[data-nav="in"]');
      await page.click('[data-nav="left"]');
      await new Promise((resolve) => setTimeout(resolve, 400));
      const shown = await view(page, 'shared-original');
      const url = await page.evaluate(() => location.href);
      assert.match(url, /camera=/);
      const other = await openViewer(browser, url);
      const reopened = await view(other.page, 'shared-reopened');
      await other.page.close();
      assert.deepEqual(other.errors, []);
      assert.ok(difference(shown, reopened) < 0.002, 'the same image');
    });

    const preset = sharedData('madrid-aqm/initTransferColors_aqm.json');
    await t.test("the paper's preset loads from a file", { skip: preset.skip }, async () => {
      const input = await page.$('#preset-file');
      await input.uploadFile(preset.file);
      await page.waitForFunction(() => window.canyonViewer.editor.points[10][0] === 241);
      const points = await page.evaluate(() => window.canyonViewer.editor.points);
      assert.deepEqual(points[10], [241, 30, 0, 255]);
      assert.deepEqual(points[17], [255, 255, 255, 255]);
    });

    await page.close();
    assert.deepEqual(errors, []);

    await t.test('a broken dataset address shows the banner', async () => {
      const broken = await browser.newPage();
      await broken.goto(`${vite.origin}/?dataset=${encodeURIComponent('/no/such/dataset/')}`);
      await broken.waitForSelector('#banner:not([hidden]) .error', { timeout: 30000 });
      const text = await broken.evaluate(() => document.getElementById('banner').textContent);
      await broken.close();
      assert.match(text, /no\/such\/dataset\/dataset\.json/);
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});
