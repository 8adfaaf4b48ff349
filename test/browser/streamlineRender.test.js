// Streamlines in the hybrid pipeline, in headless Chromium: a tube along a uniform wind is drawn
// as opaque geometry, so a building in front of it hides it and a temperature volume in front of
// it veils it by exactly the volume's opacity; a scalar atlas given as wind is refused with a
// message.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { REPOSITORY } from '../helpers/sharedData.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { writePng } from '../../tools/io/pngFile.js';
import { packAtlas } from '../../src/shared/atlasLayout.js';
import { encodeVectorField } from '../../src/shared/valueEncoding.js';
import { ANALYTIC_LAYOUT } from '../helpers/analyticPage.js';

const output = path.join(REPOSITORY, 'test/output/streamlines');
const ALPHA_BYTE = 26;
const ALPHA = ALPHA_BYTE / 255;
const TABLE = Array.from({ length: 256 }, () => [255, 0, 0, ALPHA_BYTE]).flat();
const layout = ANALYTIC_LAYOUT;

/** An 8 × 8 × 8 atlas with its layout (and, for wind, its variable) in the PNG. */
function atlas(name, codes, channels, variable) {
  fs.mkdirSync(output, { recursive: true });
  writePng(path.join(output, `${name}.png`), packAtlas(codes, layout, channels), 32, 16, channels, {
    'canyon:atlas': JSON.stringify(layout),
    'canyon:variable': JSON.stringify(variable),
  });
  return `/test/output/streamlines/${name}.png`;
}

async function render(browser, origin, query) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.setViewport({ width: 64, height: 64 });
  await page.goto(`${origin}/test/browser/pages/streamlines.html?${new URLSearchParams(query)}`);
  await page.waitForFunction('window.drawn === true', { timeout: 60000 });
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
  const banner = await page.evaluate(
    () => document.querySelector('.canyon-errors')?.textContent ?? '',
  );
  const shot = PNG.sync.read(
    await page.screenshot({ clip: { x: 0, y: 0, width: 64, height: 64 } }),
  );
  await page.close();
  assert.deepEqual(errors, []);
  const at = (x, y) => Array.from(shot.data.subarray(4 * (y * 64 + x), 4 * (y * 64 + x) + 3));
  return { at, banner };
}

const near = (actual, expected, tolerance, label) =>
  expected.forEach((value, n) =>
    assert.ok(
      Math.abs(actual[n] - value) <= tolerance,
      `${label}: got ${actual}, expected ${expected.map((v) => v.toFixed(1))}`,
    ),
  );

test('streamlines in the hybrid pipeline', { skip: browserSkip }, async (t) => {
  const count = 512;
  const u = new Float32Array(count).fill(1);
  const zero = new Float32Array(count);
  const { codes: windCodes } = encodeVectorField([u, zero, zero], [-2, 2]);
  const wind = atlas('uniform-wind', windCodes, 3, {
    name: 'wind',
    kind: 'vector',
    units: 'm/s',
    range: [-2, 2],
    spacing: [1, 1, 1],
  });
  const temperature = atlas('constant', new Uint8Array(count).fill(200), 1, {
    name: 'temperature',
    kind: 'scalar',
    units: 'K',
    range: [290, 310],
    spacing: [1, 1, 1],
  });
  const vite = await startVite();
  const browser = await launchBrowser();
  try {
    // the tube runs along the middle row (y = 32) from x ≈ 13 to 53; the occluder covers
    // x ≈ 36 to 49 of it
    const plain = await render(browser, vite.origin, { wind });
    const line = plain.at(20, 32);

    await t.test('a tube along the wind, coloured by its speed', () => {
      assert.equal(plain.banner, '');
      assert.ok(
        line[0] > 80 && line[1] > 80 && line[2] < line[1],
        `yellow (1 m/s of 0..1): ${line}`,
      );
      near(plain.at(20, 10), [0, 0, 0], 0, 'off the line: the background');
      near(plain.at(58, 32), [0, 0, 0], 0, 'past the end of the box: nothing');
    });

    await t.test('a building in front hides the line behind it', async () => {
      const { at } = await render(browser, vite.origin, { wind, occluder: '1' });
      near(at(44, 32), [0, 255, 0], 1, 'the building where it covers the line');
      near(at(20, 32), line, 1, 'the line where nothing covers it');
    });

    await t.test('a temperature volume in front veils the line by its opacity', async () => {
      const { at } = await render(browser, vite.origin, {
        wind,
        veil: '1',
        atlas: temperature,
        table: JSON.stringify(TABLE),
      });
      // eight voxels of the veil in front: opacity A over the line, A of red over the background
      const opacity = 1 - (1 - ALPHA) ** 8;
      near(at(20, 16), [255 * opacity, 0, 0], 2, 'the veil over the background');
      near(
        at(20, 32),
        [255 * opacity + (1 - opacity) * line[0], (1 - opacity) * line[1], (1 - opacity) * line[2]],
        3,
        'the veil over the line',
      );
    });

    await t.test('a line in front of a volume hides the volume behind it', async () => {
      const { at } = await render(browser, vite.origin, {
        wind,
        veil: 'behind',
        atlas: temperature,
        table: JSON.stringify(TABLE),
      });
      const opacity = 1 - (1 - ALPHA) ** 8;
      near(at(20, 16), [255 * opacity, 0, 0], 2, 'the volume beside the line');
      near(at(20, 32), line, 1, 'the line, untouched by the volume behind it');
    });

    await t.test('a scalar atlas given as wind is refused with a message', async () => {
      const { banner } = await render(browser, vite.origin, { wind: temperature });
      assert.match(
        banner,
        /constant\.png is not a wind \(vector\) atlas but the scalar temperature/,
      );
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});
