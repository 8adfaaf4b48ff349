// The first view of a dataset nobody has tuned shows the field and the buildings (issue 22): PALM
// θ opened as an opaque red column, the sample as a faint haze, wind speed as a slab. On the
// sample, the real PALM-4U output with its static driver and real WRF output, each opened as a
// scientist opens it (no function in the address):
// - every roof shows through the volume: seen from the top, roof pixels with the volume on
//   differ from the volume-off picture by less than half of the roofs' brightness;
// - the volume shows structure: at least MIN_COLOURS distinct colours where it is drawn;
// - the default view is the golden image of its dataset (look at it before updating one).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer, viewerPicture } from '../helpers/viewerPage.js';
import { assertGolden } from '../helpers/golden.js';
import { convertOk } from '../helpers/runTool.js';
import { makeSample } from '../../tools/sample.js';

// distinct colours (5 bits a channel) where the volume changes the picture
const MIN_COLOURS = 40;
const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const driver = sharedData('palm/urban_environment_static');
const wrf = sharedData('wrf/wrf_d01_allvars_cropped.nc');
// under public/datasets (git-ignored), so that the dev server serves them
const folder = path.join(REPOSITORY, `public/datasets/.default-views-${process.pid}`);

const DATASETS = {
  sample: { skip: false, make: async () => 'datasets/sample/' },
  palm: {
    skip: palm.skip || driver.skip,
    make: () =>
      converted('palm', [
        ...['theta', 'u', 'v', 'w'].flatMap((name) => ['--var', `${name}=${palm.file}:${name}`]),
        ...['--wind', 'u,v,w', '--buildings', driver.file],
      ]),
  },
  wrf: {
    skip: wrf.skip,
    make: () =>
      converted('wrf', [
        ...['theta', 'U', 'V', 'W'].flatMap((name) => ['--var', `${name}=${wrf.file}:${name}`]),
        ...['--wind', 'U,V,W'],
      ]),
  },
};

/** A dataset converted from the shared files into the served folder: its address. */
function converted(name, args) {
  fs.mkdirSync(folder, { recursive: true });
  convertOk(path.join(folder, name), ...args);
  return `datasets/${path.basename(folder)}/${name}/`;
}

/** The top view of the viewer at `address`, the overlays put aside. */
async function topView(browser, origin, address, before = async () => {}) {
  const { page, errors } = await openViewer(browser, `${origin}/?${address}`, {
    width: 1000,
    height: 700,
  });
  // (what the caller takes of the first view, on the same page)
  await before(page);
  await page.click('[data-nav="top"]');
  await new Promise((resolve) => setTimeout(resolve, 500));
  const picture = await viewerPicture(page);
  await page.close();
  return { picture, errors };
}

/** Roof pixels: light, reddish ones in the volume-off picture (buildings.x3d's roof colour). */
const isRoof = (data, p) => data[p] > 150 && data[p] > data[p + 2] + 30;

function roofChange(on, off) {
  let roofs = 0;
  let change = 0;
  let brightness = 0;
  for (let p = 0; p < off.data.length; p += 4) {
    if (!isRoof(off.data, p)) continue;
    roofs++;
    for (let c = 0; c < 3; c++) {
      change += Math.abs(on.data[p + c] - off.data[p + c]);
      brightness += off.data[p + c];
    }
  }
  return { roofs, share: change / brightness };
}

function volumeColours(on, off) {
  const colours = new Set();
  for (let p = 0; p < on.data.length; p += 4) {
    const moved = [0, 1, 2].some((c) => Math.abs(on.data[p + c] - off.data[p + c]) > 12);
    if (moved)
      colours.add((on.data[p] >> 3) | ((on.data[p + 1] >> 3) << 5) | ((on.data[p + 2] >> 3) << 10));
  }
  return colours.size;
}

test(
  'the first view shows the field and the buildings',
  { skip: browserSkip, timeout: 900000 },
  async (t) => {
    process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
    if (!fs.existsSync(path.join(REPOSITORY, 'public/datasets/sample/dataset.json')))
      await makeSample({ quiet: true });
    const vite = await startVite();
    const browser = await launchBrowser();
    const version = await browser.version();
    try {
      for (const [name, { skip, make }] of Object.entries(DATASETS))
        await t.test(name, { skip }, async () => {
          const address = `dataset=${await make()}`;
          let first = null;
          const on = await topView(browser, vite.origin, address, async (page) => {
            first = await viewerPicture(page);
          });
          const off = await topView(browser, vite.origin, `${address}&opacity=0`);
          const { roofs, share } = roofChange(on.picture, off.picture);
          if (name !== 'wrf') {
            assert.ok(roofs > 500, `${name}: the roofs are seen from the top (${roofs} pixels)`);
            assert.ok(
              share < 0.5,
              `${name}: the roofs show through the volume (${share.toFixed(2)})`,
            );
          }
          const colours = volumeColours(on.picture, off.picture);
          assert.ok(
            colours >= MIN_COLOURS,
            `${name}: the volume has structure (${colours} colours)`,
          );
          assertGolden(`default-${name}`, first, version);
          assert.deepEqual([...on.errors, ...off.errors], []);
        });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
