// The viewer's first view shows the field and where it matters: a dataset whose first scalar is
// a cloud fraction opens on θ; PALM's district opens framed on its buildings and the air about
// them, not its whole box; `exaggerate` in the address stretches the heights of everything in
// the grid frame and says so on the view; the map furniture (a scale bar that follows the zoom,
// a north arrow that turns with the camera, the time in UTC) is drawn over the view.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { convertOk } from '../helpers/runTool.js';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';

// under public/datasets (git-ignored), so that the dev server serves them from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.camera-${process.pid}`);
const palmOutput = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const palmDriver = sharedData('palm/urban_environment_static');
const START = '2020-07-01T12:00:00.000Z';

/** 8 × 6 × 3 cells of 4 m: a cloud fraction first, then θ, and a start time. */
function writeSmall() {
  fs.mkdirSync(folder, { recursive: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  const grid = { dimensions: [8, 6, 3], spacing: [4, 4, 4] };
  const field = (f) => new Float32Array(8 * 6 * 3).map((_, n) => f(n));
  writeEulagDump(
    path.join(folder, 'C_0.txt'),
    field((n) => (n % 10) / 10),
    grid,
  );
  writeEulagDump(
    path.join(folder, 'T_0.txt'),
    field((n) => 300 + (n % 8)),
    grid,
  );
  const out = path.join(folder, 'small');
  convertOk(out, '--var', `CLDFRA=${folder}/C_*.txt`, '--var', `theta=${folder}/T_*.txt`);
  const file = path.join(out, 'dataset.json');
  const dataset = JSON.parse(fs.readFileSync(file, 'utf8'));
  fs.writeFileSync(file, JSON.stringify({ ...dataset, startTime: START }));
  return `datasets/${path.basename(folder)}/small/`;
}

/** What the furniture's canvas says it shows, and whether its bottom right corner is drawn. */
const furniture = (page) =>
  page.evaluate(() => {
    const canvas = document.getElementById('furniture');
    const { width, height } = canvas;
    const corner = canvas.getContext('2d').getImageData(width - 150, height - 60, 150, 60).data;
    let drawn = 0;
    for (let n = 3; n < corner.length; n += 4) drawn += corner[n] > 0 ? 1 : 0;
    return {
      label: canvas.getAttribute('aria-label'),
      scale: canvas.dataset.scale,
      north: Number(canvas.dataset.north),
      drawn: drawn / (corner.length / 4),
      events: getComputedStyle(canvas).pointerEvents,
    };
  });

/** A bar's label as metres ("200 m", "2 km"). */
const metres = (label) => {
  const [value, unit] = label.split(' ');
  return Number(value) * (unit === 'km' ? 1000 : 1);
};

/** Resolves after the view has drawn a few more frames (x3dom, then the furniture). */
const frames = (page, count = 6) =>
  page.evaluate(async (n) => {
    window.canyonViewer.volume._nameSpace.doc.needRender = true;
    for (let k = 0; k < n; k++) await new Promise((resolve) => requestAnimationFrame(resolve));
  }, count);

/** The volume's height in the world (its grid frame's y), metres × the exaggeration. */
const volumeHeight = (page) =>
  page.evaluate(() => {
    const { volume, dataset } = window.canyonViewer;
    const { SFVec3f } = window.x3dom.fields;
    const height = dataset.grid.dimensions[2] * dataset.grid.spacing[2];
    const model = volume.getCurrentTransform();
    const [top, bottom] = [height / 2, -height / 2].map(
      (z) => model.multMatrixPnt(new SFVec3f(0, 0, z)).y,
    );
    return { world: top - bottom, metres: height };
  });

test(
  'the first view: the usual field, framed where it matters, with map furniture',
  { skip: browserSkip, timeout: 300000 },
  async (t) => {
    const small = writeSmall();
    const vite = await startVite();
    const browser = await launchBrowser();
    const open = (query) =>
      openViewer(browser, `${vite.origin}/?${query}`, { width: 1200, height: 800 });
    try {
      await t.test('a cloud fraction first, θ second: it opens on θ', async () => {
        const { page, errors } = await open(`dataset=${small}`);
        const facts = await page.evaluate(() => ({
          variable: window.canyonViewer.state.variable,
          options: [...document.querySelectorAll('#variable option')].map((o) => [
            o.value,
            o.selected,
          ]),
          banner: document.getElementById('banner').textContent,
          search: location.search,
          scalars: Object.entries(window.canyonViewer.dataset.variables)
            .filter(([, variable]) => variable.kind === 'scalar')
            .map(([name]) => name),
        }));
        assert.equal(facts.variable, 'theta');
        // the picker keeps the dataset's order (CLDFRA, theta, and whatever the converter adds)
        assert.deepEqual(
          facts.options.map(([name]) => name),
          facts.scalars,
        );
        assert.deepEqual(facts.scalars.slice(0, 2), ['CLDFRA', 'theta']);
        assert.deepEqual(
          facts.options.filter(([, selected]) => selected),
          [['theta', true]],
        );
        assert.equal(facts.banner, '');
        assert.doesNotMatch(facts.search, /variable=/, 'the default stays out of the address');

        // the furniture: drawn bottom right, out of the mouse's way, the time in UTC
        const first = await furniture(page);
        assert.ok(first.drawn > 0.2, `the corner is drawn (${first.drawn})`);
        assert.equal(first.events, 'none');
        assert.match(
          first.label,
          /^scale bar \d+(\.\d+)? k?m, north -?\d+° from up, 2020-07-01 12:00:00 UTC$/,
        );
        assert.doesNotMatch(first.label, /z ×/, 'no exaggeration, none said');
        // the overview looks from south of south-east: north up and to the right
        assert.ok(first.north > 20 && first.north < 70, `north ${first.north}°`);
        // the scale bar follows the zoom
        for (let n = 0; n < 4; n++) await page.click('[data-nav="in"]');
        await frames(page);
        const zoomed = await furniture(page);
        assert.ok(metres(zoomed.scale) < metres(first.scale), `${first.scale} → ${zoomed.scale}`);
        // straight down on an unrotated grid, north up
        await page.click('[data-nav="top"]');
        await frames(page);
        assert.equal((await furniture(page)).north, 0);
        // the figure draws it too: the scale bar's light line in its bottom right corner
        const light = await page.evaluate(async () => {
          const figure = await window.canyonViewer.figure.render(1);
          const [width, height] = [160, 40];
          const { data } = figure
            .getContext('2d')
            .getImageData(figure.width - width, figure.height - height, width, height);
          let count = 0;
          for (let n = 0; n < data.length; n += 4) count += data[n] > 200 && data[n + 2] > 200;
          return count;
        });
        assert.ok(light > 100, `the figure's scale bar: ${light} light pixels`);
        await page.close();
        assert.deepEqual(errors, []);
      });

      await t.test('exaggerate=10 stretches the heights, and the view says so', async () => {
        const { page, errors } = await open(`dataset=${small}&exaggerate=10`);
        await frames(page);
        assert.equal(
          await page.$eval('#grid-frame', (frame) => frame.getAttribute('scale')),
          '1 1 10',
        );
        const stretched = await volumeHeight(page);
        assert.ok(
          Math.abs(stretched.world - 10 * stretched.metres) < 1e-6,
          JSON.stringify(stretched),
        );
        assert.match((await furniture(page)).label, /, z × 10$/);
        assert.equal(await page.$eval('#exaggerate', (input) => input.value), '10');
        // the probe reads true metres: every answer over the view lies inside the grid's height
        const heights = await page.evaluate(async () => {
          const { probe, dataset } = window.canyonViewer;
          const canvas = document.querySelector('#scene canvas');
          const found = [];
          for (const fx of [0.3, 0.5, 0.7])
            for (const fy of [0.4, 0.5, 0.6]) {
              const result = await probe.probeAt(fx * canvas.width, fy * canvas.height);
              if (result?.position) found.push(result.position[2]);
            }
          return { found, top: dataset.grid.dimensions[2] * dataset.grid.spacing[2] };
        });
        assert.ok(heights.found.length > 0, 'the probe answers');
        for (const z of heights.found)
          assert.ok(z >= -1e-6 && z <= heights.top + 1e-6, `a probe at ${z} m of ${heights.top}`);
        // changed in the view: the same, live, and in the address
        await page.$eval('#exaggerate', (input) => {
          input.value = '5';
          input.dispatchEvent(new Event('change'));
        });
        await page.waitForFunction(() => /[?&]exaggerate=5\b/.test(location.search));
        await frames(page);
        const five = await volumeHeight(page);
        assert.ok(Math.abs(five.world - 5 * five.metres) < 1e-6, JSON.stringify(five));
        assert.match((await furniture(page)).label, /, z × 5$/);
        await page.close();
        assert.deepEqual(errors, []);
      });

      await t.test(
        "PALM's district opens on its buildings, not its whole 122 m box",
        { skip: palmOutput.skip || palmDriver.skip },
        async () => {
          const out = path.join(folder, 'palm');
          convertOk(out, '--var', `theta=${palmOutput.file}:theta`, '--buildings', palmDriver.file);
          // the volume clear: what is not background is the buildings
          const { page, errors } = await open(
            `dataset=datasets/${path.basename(folder)}/palm/&opacity=0`,
          );
          const overview = await buildingsShare(page);
          await page.evaluate(async () => {
            const { datasetOverview } = await import('/src/shared/sceneMarkup.js');
            const view = document.getElementById('view');
            const whole = datasetOverview(
              window.canyonViewer.dataset,
              view.clientWidth / view.clientHeight,
            );
            window.canyonViewer.navigation.setCamera({
              eye: whole.position,
              target: whole.centre,
              up: [0, 1, 0],
            });
          });
          const wholeBox = await buildingsShare(page);
          // measured: 25 % of the view framed on the region, 12 % on the whole box
          assert.ok(overview > 0.2, `the buildings' box covers ${overview} of the view`);
          assert.ok(overview > 1.6 * wholeBox, `${overview} framed, ${wholeBox} on the whole box`);
          assert.match((await furniture(page)).label, /2019-03-06 10:00:00 UTC/);
          await page.close();
          assert.deepEqual(errors, []);
        },
      );
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);

/** The share of the view the bounding box of what is not background covers (legends hidden). */
async function buildingsShare(page) {
  await page.evaluate(async () => {
    for (const id of ['legend-box', 'furniture'])
      document.getElementById(id).style.visibility = 'hidden';
    const volume = window.canyonViewer.volume;
    const drawn = volume.drawStats?.draws;
    volume._nameSpace.doc.needRender = true;
    for (let n = 0; n < 100 && volume.drawStats?.draws === drawn; n++)
      await new Promise((resolve) => requestAnimationFrame(resolve));
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  });
  const png = PNG.sync.read(await (await page.$('#scene canvas')).screenshot({ type: 'png' }));
  const background = png.data.subarray(0, 3);
  const box = [Infinity, Infinity, -1, -1];
  for (let y = 0; y < png.height; y++)
    for (let x = 0; x < png.width; x++) {
      const n = 4 * (y * png.width + x);
      const off = [0, 1, 2].reduce((sum, c) => sum + Math.abs(png.data[n + c] - background[c]), 0);
      if (off <= 30) continue;
      box[0] = Math.min(box[0], x);
      box[1] = Math.min(box[1], y);
      box[2] = Math.max(box[2], x);
      box[3] = Math.max(box[3], y);
    }
  if (box[2] < 0) return 0;
  return ((box[2] - box[0] + 1) * (box[3] - box[1] + 1)) / (png.width * png.height);
}
