// The variable picker: a dataset of several scalars lists them all (with their units); choosing
// one reopens the view on it, with its own range in the editor and the legend, and the address
// says which. A second variable ("with") is drawn over the first with its own function.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { PNG } from 'pngjs';
import { openViewer, viewerDrawn } from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { convertOk } from '../helpers/runTool.js';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';
import { overlayPoints } from '../../src/shared/transferPoints.js';
import { encodePoints } from '../../src/app/addressKeys.js';

// under public/datasets (git-ignored), so that the dev server serves it from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.picker-${process.pid}`);

function writeDataset() {
  fs.mkdirSync(folder, { recursive: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  const grid = { dimensions: [8, 6, 3], spacing: [4, 4, 4] };
  const field = (f) => new Float32Array(8 * 6 * 3).map((_, n) => f(n));
  writeEulagDump(
    path.join(folder, 'T_0.txt'),
    field((n) => 300 + (n % 8)),
    grid,
  );
  writeEulagDump(
    path.join(folder, 'Q_0.txt'),
    field((n) => 5 + (n % 5) / 10),
    grid,
  );
  convertOk(
    path.join(folder, 'dataset'),
    '--var',
    `temperature=${folder}/T_*.txt`,
    '--var',
    `humidity=${folder}/Q_*.txt`,
    '--units',
    'temperature=K',
    '--units',
    'humidity=g/kg',
  );
}

test(
  'the variable picker reopens the view on another scalar',
  { skip: browserSkip, timeout: 180000 },
  async () => {
    writeDataset();
    const vite = await startVite();
    const browser = await launchBrowser();
    try {
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      const drawn = () => viewerDrawn(page);
      await page.goto(`${vite.origin}/?dataset=datasets/${path.basename(folder)}/dataset/`);
      await drawn();
      const options = await page.evaluate(() =>
        [...document.querySelectorAll('#variable option')].map((o) => [
          o.value,
          o.textContent,
          o.selected,
        ]),
      );
      assert.deepEqual(options, [
        ['temperature', 'temperature (K)', true],
        ['humidity', 'humidity (g/kg)', false],
      ]);
      assert.match(
        await page.evaluate(() => document.getElementById('legend-ticks').textContent),
        / K/,
      );
      await Promise.all([page.waitForNavigation(), page.select('#variable', 'humidity')]);
      await drawn();
      assert.match(page.url(), /[?&]variable=humidity\b/);
      assert.equal(await page.evaluate(() => window.canyonViewer.state.variable), 'humidity');
      assert.match(
        await page.evaluate(() => document.getElementById('legend-ticks').textContent),
        /g\/kg/,
      );
      // humidity's function changed, then to temperature and back: each variable comes back
      // with the function it was left with
      await page.evaluate(() => window.canyonViewer.editor.setOpacity(9, 17));
      await Promise.all([page.waitForNavigation(), page.select('#variable', 'temperature')]);
      await drawn();
      assert.notEqual(await page.evaluate(() => window.canyonViewer.editor.points[9][3]), 17);
      await Promise.all([page.waitForNavigation(), page.select('#variable', 'humidity')]);
      await drawn();
      assert.equal(await page.evaluate(() => window.canyonViewer.editor.points[9][3]), 17);
      // and the address says so: a colleague's browser, which remembers no function, opens it
      // on the same function and window
      await page.waitForFunction(() => /[?&]tf=/.test(location.search));
      const colleague = await browser.createBrowserContext();
      const other = await colleague.newPage();
      await other.goto(page.url());
      await viewerDrawn(other);
      const functionOf = (p) =>
        p.evaluate(() => ({
          points: window.canyonViewer.editor.points,
          window: window.canyonViewer.editor.window,
        }));
      assert.deepEqual(await functionOf(other), await functionOf(page));
      await colleague.close();
      assert.deepEqual(errors, []);
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);

test(
  'a second variable is drawn over the first, with its own function, legend and address',
  { skip: browserSkip, timeout: 240000 },
  async () => {
    if (!fs.existsSync(path.join(folder, 'dataset'))) writeDataset();
    const vite = await startVite();
    const browser = await launchBrowser();
    const base = `${vite.origin}/?dataset=datasets/${path.basename(folder)}/dataset/`;
    // the rendered view alone: the legends over it (two with a second variable) put aside
    const view = async (page) => {
      await page.evaluate(() => {
        document.getElementById('legend-box').style.visibility = 'hidden';
      });
      return PNG.sync.read(await (await page.$('#scene canvas')).screenshot({ type: 'png' }));
    };
    try {
      const alone = await openViewer(browser, base);
      const first = await view(alone.page);
      await alone.page.close();

      // (the overlay's fixed function: humidity's five values would get a first function that
      // draws only its highest, too little to tell the pictures apart)
      const { page, errors } = await openViewer(
        browser,
        `${base}&with=humidity&tf2=${encodePoints(overlayPoints())}`,
      );
      const options = await page.evaluate(() =>
        [...document.querySelectorAll('#variable-b option')].map((o) => [o.value, o.selected]),
      );
      assert.deepEqual(options, [
        ['', false],
        ['humidity', true],
      ]);
      const shown = await page.evaluate(() => ({
        editor: !document.getElementById('tf-b-box').hidden,
        legend: document.getElementById('legend-b-name').textContent,
        ticks: document.getElementById('legend-b-ticks').textContent,
        frames: document.getElementById('blend')._x3domNode.describeStyle().frames.length,
      }));
      assert.deepEqual(
        { ...shown, ticks: /g\/kg/.test(shown.ticks) },
        { editor: true, legend: 'with: humidity (g/kg)', ticks: true, frames: 1 },
      );
      const both = await view(page);
      assert.ok(differing(first, both) > 100, 'humidity changes the picture');
      // the second variable made clear: the first alone again, to the pixel
      await page.evaluate(() => {
        const { editorB } = window.canyonViewer;
        editorB.load(editorB.points.map(([r, g, b]) => [r, g, b, 0]));
      });
      await page.evaluate(
        () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
      );
      const cleared = await view(page);
      assert.equal(differing(first, cleared), 0, 'a clear second variable changes nothing');
      await page.waitForFunction(() => /[?&]tf2=/.test(location.search));
      assert.match(page.url(), /[?&]with=humidity\b/);
      assert.deepEqual(errors, []);
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);

/** How many pixels of two same-sized screenshots differ by more than 2 in a channel. */
function differing(a, b) {
  let count = 0;
  for (let n = 0; n < a.data.length; n += 4)
    if ([0, 1, 2].some((c) => Math.abs(a.data[n + c] - b.data[n + c]) > 2)) count++;
  return count;
}
