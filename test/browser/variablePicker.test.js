// The variable picker: a dataset of several scalars lists them all (with their units); choosing
// one reopens the view on it, with its own range in the editor and the legend, and the address
// says which.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { viewerDrawn } from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { convertOk } from '../helpers/runTool.js';
import { writeEulagDump } from '../../tools/lib/eulagWriter.js';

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
      assert.deepEqual(errors, []);
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
