// Every colour bar over the view names its layer, its variable and units, and goes while its
// layer is off (issue 22: up to three bars were shown with no names, and the wind's stayed after
// the streamlines were switched off).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { REPOSITORY } from '../helpers/sharedData.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { makeSample } from '../../tools/sample.js';

const sample = path.join(REPOSITORY, 'public/datasets/sample/dataset.json');

// the sections' bar names both, with what each draws (sectionSample.js)
const SECTIONS =
  "section at 2 m (a layer's centre), vertical section across x at 500 m (interpolated from " +
  '498 and 502 m): temperature (K)';

/** The bars shown over the view: their names, in order. */
const shownBars = (page) =>
  page.evaluate(() =>
    [...document.querySelectorAll('#legend-box canvas')]
      .filter((bar) => bar.offsetParent !== null)
      .map((bar) => bar.parentElement.querySelector('.legend-name')?.textContent ?? ''),
  );

test(
  'each colour bar names its layer and goes with it',
  { skip: browserSkip, timeout: 300000 },
  async () => {
    if (!fs.existsSync(sample)) await makeSample({ quiet: true });
    const vite = await startVite();
    const browser = await launchBrowser();
    try {
      const { page, errors } = await openViewer(
        browser,
        `${vite.origin}/?dataset=datasets/sample/&section=2&vsection=x:500`,
      );
      await page.waitForFunction(
        () =>
          document.getElementById('wind-legend-name').textContent !== '' &&
          document.getElementById('section-legend-name').textContent !== '',
        { timeout: 120000 },
      );
      assert.deepEqual(await shownBars(page), [
        'volume: temperature (K)',
        SECTIONS,
        'streamlines: wind speed (m/s)',
      ]);
      await page.click('#layer-wind');
      assert.deepEqual(await shownBars(page), ['volume: temperature (K)', SECTIONS]);
      await page.click('#layer-temperature');
      assert.deepEqual(await shownBars(page), [SECTIONS]);
      await page.click('#layer-wind');
      assert.deepEqual(await shownBars(page), [SECTIONS, 'streamlines: wind speed (m/s)']);
      // the address keeps the volume off: reopened, its bar is not there
      await page.waitForFunction(() => /[?&]hide=temperature\b/.test(location.search));
      // (the volume hidden does not draw: the wind's bar says the page is up)
      const again = await browser.newPage();
      const againErrors = [];
      again.on('pageerror', (error) => againErrors.push(error.message));
      await again.goto(page.url());
      await again.waitForFunction(
        () => document.getElementById('wind-legend-name').textContent !== '',
        { timeout: 150000 },
      );
      assert.equal(
        (await shownBars(again)).some((name) => name.startsWith('volume')),
        false,
      );
      assert.deepEqual([...errors, ...againErrors], []);
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
