// The viewer's render styles (the address's `style`): translucent, shaded, MIP and an isosurface
// at a value in the variable's units, each the X3D composition viewStyles.js promises, chosen
// from the picker and kept in the address; and golden images of the sample district drawn each
// way and with two variables at once (temperature with the wind speed over it).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { assertGolden } from '../helpers/golden.js';
import { makeSample, sampleNeedsMaking } from '../../tools/sample.js';
import { valueToCode } from '../../src/shared/viewStyles.js';

const sample = path.join(REPOSITORY, 'public/datasets/sample');
// wind hidden: the pictures are the volume's
const BASE = '/?hide=wind';

/** The view alone (the side panel left out) once the latest change is drawn. */
async function view(page) {
  await page.evaluate(async () => {
    const volume = window.canyonViewer.volume;
    const drawn = volume.drawStats?.draws;
    volume._nameSpace.doc.needRender = true;
    for (let n = 0; n < 200 && volume.drawStats?.draws === drawn; n++)
      await new Promise((resolve) => requestAnimationFrame(resolve));
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  });
  const box = await (await page.$('#view')).boundingBox();
  return PNG.sync.read(await page.screenshot({ clip: box }));
}

test('the viewer draws its volume as asked', { skip: browserSkip, timeout: 600000 }, async (t) => {
  if (sampleNeedsMaking(sample)) await makeSample({ quiet: true });
  const dataset = JSON.parse(fs.readFileSync(path.join(sample, 'dataset.json'), 'utf8'));
  const range = dataset.variables.temperature.range;
  const vite = await startVite();
  const browser = await launchBrowser();
  const version = await browser.version();
  const open = (query) =>
    openViewer(browser, `${vite.origin}${BASE}${query}`, { width: 1280, height: 800 });
  try {
    await t.test(
      'each style is its X3D composition, and the picker reopens on another',
      async () => {
        const { page, errors } = await open('');
        const styles = await page.evaluate(() =>
          [...document.querySelectorAll('#render-style option')].map((option) => option.value),
        );
        assert.deepEqual(styles, ['opacity', 'shaded', 'mip', 'iso']);
        await Promise.all([page.waitForNavigation(), page.select('#render-style', 'mip')]);
        await page.waitForFunction(() => (window.canyonViewer?.volume?.drawStats?.draws ?? 0) > 1);
        assert.match(page.url(), /[?&]style=mip\b/);
        const kind = await page.evaluate(
          () => window.canyonViewer.volume.describeVolume().style.kind,
        );
        assert.equal(kind, 'projection');
        await page.close();
        assert.deepEqual(errors, []);
      },
    );

    await t.test('an isosurface at a value in kelvin is the surface of its code', async () => {
      const { page, errors } = await open('&style=iso&iso=303.5');
      const drawn = await page.evaluate(() => ({
        node: window.canyonViewer.volume.typeName(),
        values: window.canyonViewer.volume.describeVolume().style.values,
        input: document.getElementById('iso-value').value,
        units: document.getElementById('iso-units').textContent,
      }));
      assert.equal(drawn.node, 'IsoSurfaceVolumeData');
      assert.ok(Math.abs(drawn.values[0] - valueToCode(303.5, range)) < 1e-6);
      assert.deepEqual([drawn.input, drawn.units], ['303.5', 'K']);
      assertGolden('sample-iso', await view(page), version);
      await page.close();
      assert.deepEqual(errors, []);
    });

    for (const [style, name] of [
      ['shaded', 'sample-shaded'],
      ['mip', 'sample-mip'],
    ])
      await t.test(`the sample district ${style}`, async () => {
        const { page, errors } = await open(`&style=${style}`);
        assertGolden(name, await view(page), version);
        await page.close();
        assert.deepEqual(errors, []);
      });

    await t.test('two variables at once: the wind speed over the temperature', async () => {
      const { page, errors } = await open('&with=wind_speed');
      assertGolden('sample-two-variables', await view(page), version);
      const named = await page.evaluate(() => document.getElementById('legend-b-name').textContent);
      assert.equal(named, 'with: wind_speed (m/s)');
      await page.close();
      assert.deepEqual(errors, []);
    });

    await t.test('a MIP draws one variable, and says so', async () => {
      const { page } = await open('&with=wind_speed&style=mip');
      const banner = await page.evaluate(() => document.getElementById('banner').textContent);
      assert.match(banner, /draws one variable; wind_speed is not shown/);
      await page.close();
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});
