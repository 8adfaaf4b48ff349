// What the level anomaly (tools/convert/derivedAnomaly.js) shows a scientist, on the real PALM run
// (../shared/data/palm; skipped, saying so, without it or without Chromium): seen from the top,
// the volume of theta_anomaly has structure, and its pattern is the 2 m section's, warm and cool
// air both; θ's volume, stratified, shows at most one tail (the viewer's choice for it: the cool
// ground air, the warm air above it clear) and follows the section less.
//
// The measure. Three pictures from the top ([data-nav="top"]) of frame 5 (300 s; frame 0 is the
// run's horizontally uniform start, whose anomaly is 0 everywhere): the volume alone (`V`), the
// 2 m section alone (`S`: section=2, opacity=0) and neither (`bare`: opacity=0, the buildings and
// the ground). The volume's pixels are where V differs from bare; its structure is how many
// colours it has there, quantised to 16 levels a channel so that edge noise does not count
// (≥ 40). The street pixels are where S differs from bare (the section is seen: streets and
// courtyards, not roofs); on them, the Spearman rank correlation between V's red − blue and
// S's red − blue (both diverging maps, red warm, blue cool: red − blue rises with the anomaly)
// must exceed 0.3, and θ's volume, drawn the same way, correlates less. Each volume is drawn
// with the function the viewer chooses by itself (src/app/firstFunction.js) for the frame the
// address opens on. The picker names it "theta anomaly (K)".
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { convertOk } from '../helpers/runTool.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer, viewerPicture } from '../helpers/viewerPage.js';

// under public/datasets (git-ignored), so that the test's Vite serves it
const folder = path.join(REPOSITORY, `public/datasets/.anomaly-${process.pid}`);
const output = path.join(REPOSITORY, 'test/output/anomaly');
const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const staticDriver = sharedData('palm/urban_environment_static');
const FRAME = 5;

function convertPalm() {
  fs.mkdirSync(folder, { recursive: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  const vars = ['theta', 'u', 'v', 'w'].flatMap((name) => [
    '--var',
    `${name}=${palm.file}:${name}`,
  ]);
  return convertOk(
    path.join(folder, 'palm'),
    ...vars,
    '--wind',
    'u,v,w',
    '--buildings',
    staticDriver.file,
  );
}

/** Whether pixel n (a byte offset) of two pictures differs by more than 6 in a channel. */
const differs = (a, b, n) => [0, 1, 2].some((c) => Math.abs(a.data[n + c] - b.data[n + c]) > 6);

/** The colours, quantised to 16 levels a channel, of the pixels where `picture` is not `bare`. */
function quantisedColours(picture, bare) {
  const colours = new Set();
  for (let n = 0; n < picture.data.length; n += 4)
    if (differs(picture, bare, n))
      colours.add(
        ((picture.data[n] >> 4) << 8) |
          ((picture.data[n + 1] >> 4) << 4) |
          (picture.data[n + 2] >> 4),
      );
  return colours.size;
}

/** Spearman's rank correlation of `a` and `b` (ties given their mean rank). */
function rankCorrelation(a, b) {
  const ranks = (values) => {
    const order = values.map((value, n) => [value, n]).sort((x, y) => x[0] - y[0]);
    const rank = new Float64Array(values.length);
    for (let first = 0; first < order.length;) {
      let last = first;
      while (last + 1 < order.length && order[last + 1][0] === order[first][0]) last++;
      for (let n = first; n <= last; n++) rank[order[n][1]] = (first + last) / 2;
      first = last + 1;
    }
    return rank;
  };
  const [x, y] = [ranks(a), ranks(b)];
  const mean = (values) => values.reduce((sum, value) => sum + value, 0) / values.length;
  const [mx, my] = [mean(x), mean(y)];
  let [xy, xx, yy] = [0, 0, 0];
  for (let n = 0; n < x.length; n++) {
    xy += (x[n] - mx) * (y[n] - my);
    xx += (x[n] - mx) ** 2;
    yy += (y[n] - my) ** 2;
  }
  return xy / Math.sqrt(xx * yy);
}

/**
 * Over the street pixels: the rank correlation of red − blue in `volume` and in `section`, and
 * the share of them the volume colours (where it differs from `bare`).
 */
function streetCorrelation(volume, section, bare) {
  const [a, b] = [[], []];
  for (let n = 0; n < section.data.length; n += 4)
    if (differs(section, bare, n)) {
      a.push(volume.data[n] - volume.data[n + 2]);
      b.push(section.data[n] - section.data[n + 2]);
    }
  let drawn = 0;
  for (let n = 0; n < section.data.length; n += 4)
    if (differs(section, bare, n) && differs(volume, bare, n)) drawn++;
  return { pixels: a.length, rho: rankCorrelation(a, b), drawn: drawn / a.length };
}

test(
  'from the top, the anomaly volume has structure and the 2 m section’s pattern, more than θ’s',
  { skip: browserSkip || palm.skip || staticDriver.skip, timeout: 300000 },
  async (t) => {
    convertPalm();
    const vite = await startVite();
    const browser = await launchBrowser();
    const base = `${vite.origin}/?dataset=datasets/${path.basename(folder)}/palm/&hide=wind&t=${FRAME}`;
    fs.mkdirSync(output, { recursive: true });
    // a picture from the top at an address, saved, and what `inPage(page)` gives on that page
    const fromTop = async (query, name, inPage = async () => null) => {
      const { page, errors } = await openViewer(browser, `${base}&${query}`, {
        width: 900,
        height: 700,
      });
      try {
        // the frame the address opens on in (drawn as soon as the first frame is; a cold server
        // serves frame 5 later, and a picture then shows frame 0 under frame 5's function)
        await page.waitForFunction(
          () => document.getElementById('frames-progress').textContent.includes('loaded'),
          { timeout: 90000 },
        );
        await page.click('[data-nav="top"]');
        const picture = await viewerPicture(page);
        fs.writeFileSync(path.join(output, `${name}.png`), PNG.sync.write(picture));
        const given = await inPage(page);
        assert.deepEqual(errors, []);
        return { picture, given };
      } finally {
        await page.close();
      }
    };
    // the picker's option for it, as a scientist reads it
    const pickerOption = (page) =>
      page.evaluate(() => {
        const option = document.querySelector('#variable option[value="theta_anomaly"]');
        return [option.textContent, option.title];
      });
    try {
      const { picture: bare, given: option } = await fromTop(
        'variable=theta_anomaly&opacity=0',
        'bare',
        pickerOption,
      );
      assert.deepEqual(option, [
        'theta anomaly (K)',
        'theta anomaly (minus the horizontal mean of its level)',
      ]);
      const { picture: section } = await fromTop(
        'variable=theta_anomaly&section=2&opacity=0',
        'section-2m',
      );
      // each volume with the function the viewer chooses by itself, opened on frame 5
      const { picture: anomaly } = await fromTop('variable=theta_anomaly', 'anomaly');
      const { picture: theta } = await fromTop('variable=theta', 'theta');
      const colours = quantisedColours(anomaly, bare);
      const street = streetCorrelation(anomaly, section, bare);
      const layered = streetCorrelation(theta, section, bare);
      t.diagnostic(
        `anomaly: ${colours} colours, ρ ${street.rho.toFixed(2)} over ${street.pixels} street pixels, ` +
          `${Math.round(100 * street.drawn)} % of them coloured; θ: ${quantisedColours(theta, bare)} ` +
          `colours, ρ ${layered.rho.toFixed(2)}, ${Math.round(100 * layered.drawn)} % coloured`,
      );
      assert.ok(street.pixels > 5000, `${street.pixels} street pixels`);
      assert.ok(colours >= 40, `the anomaly volume has ${colours} colours`);
      assert.ok(street.rho > 0.3, `ρ ${street.rho} between the anomaly volume and the section`);
      assert.ok(street.rho > layered.rho + 0.1, `θ's volume: ρ ${layered.rho}`);
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
