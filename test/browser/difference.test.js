// A scenario difference in the viewer: A − B drawn as a volume over a range symmetric about zero,
// with B's buildings offered as a layer of their own (hidden at first) beside A's.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { convertOk, runTool } from '../helpers/runTool.js';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';

const folder = path.join(REPOSITORY, `public/datasets/.difference-${process.pid}`);
const grid = { dimensions: [8, 6, 4], spacing: [4, 4, 4] };

/** A scenario: a field and a building (missing cells) of its own. */
function scenario(name, building, offset) {
  const run = path.join(folder, `${name}-run`);
  fs.mkdirSync(run, { recursive: true });
  const values = new Float32Array(8 * 6 * 4).map((_, n) =>
    building(n) ? NaN : 300 + (n % 8) * 0.1 + offset,
  );
  writeEulagDump(path.join(run, 'T_0.txt'), values, grid);
  const out = path.join(folder, name);
  convertOk(out, '--var', `temperature=${run}/T_*.txt`, '--buildings', 'mask');
  return out;
}

test(
  "a scenario difference shows A − B, and B's buildings on demand",
  { skip: browserSkip, timeout: 180000 },
  async () => {
    process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
    const a = scenario('a', (n) => n % 8 < 2 && Math.floor(n / 8) % 6 < 2 && n < 96, 0.5);
    const b = scenario('b', (n) => n % 8 >= 6 && Math.floor(n / 8) % 6 >= 4 && n < 48, 0);
    const out = path.join(folder, 'a-minus-b');
    const { code, stderr } = runTool('tools/difference.js', ['--quiet', '--out', out, a, b]);
    assert.equal(code, 0, stderr);
    const vite = await startVite();
    const browser = await launchBrowser();
    try {
      const { page, errors } = await openViewer(
        browser,
        `${vite.origin}/?dataset=datasets/${path.basename(folder)}/a-minus-b/`,
      );
      const before = await page.evaluate(() => ({
        offered: !document.getElementById('layer-buildings-b').closest('label').hidden,
        checked: document.getElementById('layer-buildings-b').checked,
        render: document.getElementById('buildings-b').getAttribute('render'),
        legend: document.getElementById('legend-ticks').textContent,
      }));
      assert.deepEqual([before.offered, before.checked, before.render], [true, false, 'false']);
      assert.match(before.legend, /-0\.\d/, 'the legend runs through negative differences');
      await page.click('#layer-buildings-b');
      assert.equal(
        await page.evaluate(() => document.getElementById('buildings-b').getAttribute('render')),
        'true',
      );
      assert.deepEqual(errors, []);
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
