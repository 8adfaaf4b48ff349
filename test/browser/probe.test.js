// The 3D probe on a dataset built here: looking straight down at a known column with an opaque
// transfer function, a click gives the top voxel's exact value at its true position and time;
// over a building it gives the building's id and height. Pinned probes are marked in the 3D view
// at their points, numbered. And on the real PALM run (../shared/data/palm, converted with its
// static driver; skipped, saying so, without it) a click on a street, a section, the ground and
// a building each says what it hit, in metres, with the file's value within 1e-4.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { convertOk } from '../helpers/runTool.js';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';
import { readDatasetJson } from '../../tools/io/datasetReader.js';
import { geographicToWorld } from '../../src/shared/viewpoint.js';
import { quantisationError } from '../../src/shared/valueEncoding.js';
import { readWebm } from '../helpers/webm.js';
import { viridis } from '../../src/shared/colorMap.js';
import { PNG } from 'pngjs';

const folder = path.join(REPOSITORY, `public/datasets/.probe-${process.pid}`);
const grid = { dimensions: [10, 8, 5], spacing: [4, 4, 4] };
const [nx, ny, nz] = grid.dimensions;
const building = (i, j, k) => i >= 6 && i < 8 && j >= 1 && j < 3 && k < 3;
const FRAMES = 3;
const value = (i, j, k, t = 0) => 300 + 0.5 * k + 0.1 * i + 0.03 * j + 0.7 * t;

function writeDataset() {
  fs.mkdirSync(folder, { recursive: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  for (let t = 0; t < FRAMES; t++) {
    const values = new Float32Array(nx * ny * nz);
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++)
          values[i + nx * (j + ny * k)] = building(i, j, k) ? NaN : value(i, j, k, t);
    writeEulagDump(path.join(folder, `T_${t}.txt`), values, grid);
  }
  const out = path.join(folder, 'dataset');
  convertOk(
    out,
    '--var',
    `temperature=${folder}/T_*.txt`,
    '--units',
    'temperature=K',
    '--buildings',
    'mask',
  );
  return readDatasetJson(out);
}

/** The viewer's address looking straight down at a grid point, the volume opaque or not. */
function straightDown(origin, [x, y], alpha = 'ff') {
  const eye = geographicToWorld([x, y, 200]);
  const target = geographicToWorld([x, y, 0]);
  const query = new URLSearchParams({
    dataset: `datasets/${path.basename(folder)}/dataset/`,
    camera: [...eye, ...target, 0, 0, -1].join(','),
    tf: `ffffff${alpha}`.repeat(18),
    opacity: '1',
  });
  return `${origin}/?${query}`;
}

test(
  'the 3D probe gives the value under the pointer, or the building',
  { skip: browserSkip, timeout: 180000 },
  async (t) => {
    const dataset = writeDataset();
    const vite = await startVite();
    const browser = await launchBrowser();
    const open = async (point, alpha, extra = '') => {
      const { page, errors } = await openViewer(
        browser,
        `${straightDown(vite.origin, point, alpha)}${extra}`,
        { width: 1200, height: 800 },
      );
      // the canvas centre is the camera's target
      const centre = await page.evaluate(() => {
        const canvas = document.querySelector('#scene canvas');
        const box = canvas.getBoundingClientRect();
        return [box.left + box.width / 2, box.top + box.height / 2];
      });
      return { page, errors, centre };
    };
    try {
      await t.test('a click over a column gives its top voxel', async () => {
        // the centre of cell (2, 3)
        const { page, errors, centre } = await open([2.5 * 4, 3.5 * 4]);
        await page.mouse.click(...centre);
        await page.waitForFunction(() => window.canyonViewer.probe.last !== null, {
          timeout: 30000,
        });
        const result = await page.evaluate(() => window.canyonViewer.probe.last);
        assert.equal(result.kind, 'volume');
        assert.deepEqual(result.voxel, [2, 3, nz - 1]);
        // the exact value (the dumps' four decimals, as float32), by the opacity rule
        assert.equal(result.rule, 'opacity');
        assert.equal(result.exact, true);
        assert.ok(Math.abs(result.value - value(2, 3, nz - 1)) <= 1e-4, `${result.value}`);
        assert.ok(
          Math.abs(result.position[0] - 10) < 0.5 && Math.abs(result.position[1] - 14) < 0.5,
          `${result.position}`,
        );
        assert.ok(result.position[2] > 16 && result.position[2] <= 20, `${result.position}`);
        const text = await page.evaluate(() => document.getElementById('probe-result').textContent);
        assert.match(text, /temperature = 302\.29 K/);
        assert.match(text, /at x 10\.\d m, y 14\.\d m, 1\d\.\d m above the ground/);
        assert.doesNotMatch(text, /voxel|2, 3, 4/);
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test('time series and profile at the probe, pinned, and as CSV', async () => {
        // beside the building: its column has the building's gap at the bottom (cell 6, 1)
        const { page, errors, centre } = await open([6.5 * 4, 1.5 * 4]);
        await page.mouse.click(...centre);
        await page.waitForFunction(() => window.canyonViewer.plots.current !== null, {
          timeout: 30000,
        });
        const { series, columns, voxel } = await page.evaluate(
          () => window.canyonViewer.plots.current,
        );
        const { range } = dataset.variables.temperature;
        const near = (actual, expected, what) =>
          assert.ok(
            Math.abs(actual - expected) <= quantisationError(range) + 1e-9,
            `${what}: ${actual} vs ${expected}`,
          );
        assert.deepEqual(voxel, [6, 1, nz - 1]);
        assert.equal(series.length, FRAMES);
        series.forEach((v, t) => near(v, value(6, 1, nz - 1, t), `frame ${t}`));
        // the profile of frame 0: every level, the building's three missing
        assert.equal(columns[0].length, nz);
        columns[0].forEach((v, k) =>
          k < 3 ? assert.equal(v, null, `level ${k}`) : near(v, value(6, 1, k), `level ${k}`),
        );
        await page.click('#probe-pin');
        assert.equal(await page.evaluate(() => window.canyonViewer.plots.probes.length), 1);
        const csv = await page.evaluate(() => window.canyonViewer.plots.csv());
        const lines = csv.trim().split('\n');
        // one long table (probeExports.test.js tests it whole): the series, then the profile
        assert.equal(lines[0], 'probe,series,time,x,y,z,variable,value,units');
        assert.equal(lines.length, 1 + FRAMES + nz);
        // (the value plotted, to the CSV's 3 decimals for this range's 0.015 K step)
        const printed = Number(lines[1].split(',')[7]);
        assert.ok(Math.abs(printed - series[0]) <= 5e-4 + 1e-9, `CSV frame 0: ${printed}`);
        assert.equal(lines[1 + FRAMES].split(',')[7], '', 'CSV gap at the building');
        const drawn = await page.evaluate(() => document.querySelectorAll('#plots canvas').length);
        assert.equal(drawn, 2);
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test('two pinned probes are marked in 3D at their points, numbered', async () => {
        const { page, errors, centre } = await open([5 * 4, 4 * 4]);
        // two clicks on the top of the volume, each pinned: the camera looks straight down, so
        // each probed point lies under its click and its marker and label show there
        const clicks = [centre, [centre[0] + 90, centre[1] - 50]];
        for (const click of clicks) {
          await page.mouse.click(...click);
          // (pinning empties the current probe: the next one fills it)
          await page.waitForFunction(() => window.canyonViewer.plots.current !== null, {
            timeout: 30000,
          });
          await page.click('#probe-pin');
        }
        await page.evaluate(
          () =>
            new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
        );
        const state = await page.evaluate(() => {
          const view = document.getElementById('view').getBoundingClientRect();
          return {
            view: [view.left, view.top],
            probes: window.canyonViewer.plots.probes.map((probe) => probe.position),
            markers: window.canyonViewer.plots.markers.markers,
            spheres: [...document.querySelectorAll('#grid-frame #pin-markers .pin-marker')].map(
              (node) => node.getAttribute('translation'),
            ),
            labels: [...document.querySelectorAll('#view .pin-labels span')].map((label) => [
              label.textContent,
              label.hidden,
            ]),
          };
        });
        assert.equal(state.probes.length, 2);
        assert.deepEqual(
          state.markers.map((marker) => marker.number),
          [1, 2],
        );
        assert.deepEqual(state.labels, [
          ['1', false],
          ['2', false],
        ]);
        state.markers.forEach((marker, n) => {
          // at the probed point (grid metres), the top of the volume, under its click
          assert.deepEqual(marker.position, state.probes[n]);
          assert.deepEqual(state.spheres[n].split(' ').map(Number), state.probes[n]);
          assert.ok(marker.position[2] > 16 && marker.position[2] <= 20, `${marker.position}`);
          const [x, y] = [clicks[n][0] - state.view[0], clicks[n][1] - state.view[1]];
          assert.ok(
            Math.hypot(marker.label.x - x, marker.label.y - y) < 4,
            `label ${n + 1} at ${marker.label.x}, ${marker.label.y}, clicked at ${x}, ${y}`,
          );
          // a sphere of the grid's size: a few metres, not a voxel's corner nor the district
          assert.ok(marker.radius >= 1 && marker.radius <= 4, `${marker.radius}`);
        });
        assert.notDeepEqual(state.markers[0].position, state.markers[1].position);
        // the spheres show over the white volume in their series' colours (#f2c14e, #5fa8d3)
        const file = path.join(REPOSITORY, 'test/output/probe/pinned.png');
        fs.mkdirSync(path.dirname(file), { recursive: true });
        const box = await (await page.$('#view')).boundingBox();
        await page.screenshot({ path: file, clip: box });
        const picture = PNG.sync.read(fs.readFileSync(file));
        const pixel = ([x, y]) => {
          const at = 4 * (Math.round(y - box.y) * picture.width + Math.round(x - box.x));
          return [...picture.data.subarray(at, at + 3)];
        };
        [
          [242, 193, 78],
          [95, 168, 211],
        ].forEach((colour, n) => {
          const seen = pixel(clicks[n]);
          assert.ok(
            seen.every((channel, c) => Math.abs(channel - colour[c]) <= 40),
            `marker ${n + 1}: ${seen} against ${colour} (${file})`,
          );
        });
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test(
        'Save image renders the view at twice its pixels, with title and legend',
        async () => {
          const { page, errors } = await open([5 * 4, 4 * 4]);
          const figure = await page.evaluate(async () => {
            const view = document.getElementById('view');
            const canvas = await window.canyonViewer.figure.render(2);
            const context = canvas.getContext('2d');
            // the legend's corner (bottom left) and the title's band hold drawn pixels
            const drawn = (x, y, w, h) => {
              const { data } = context.getImageData(x, y, w, h);
              let count = 0;
              for (let p = 0; p < data.length; p += 4)
                if (
                  Math.abs(data[p] - 18) + Math.abs(data[p + 1] - 20) + Math.abs(data[p + 2] - 22) >
                  60
                )
                  count++;
              return count;
            };
            return {
              size: [canvas.width, canvas.height],
              view: [view.clientWidth, view.clientHeight],
              legend: drawn(32, canvas.height - 120, 600, 100),
              title: drawn(0, 0, 600, 80),
              after: await (async () => {
                for (let n = 0; n < 60; n++) {
                  await new Promise((resolve) => requestAnimationFrame(resolve));
                  if (document.querySelector('#scene canvas').width === view.clientWidth) break;
                }
                return document.querySelector('#scene canvas').width;
              })(),
            };
          });
          assert.deepEqual(figure.size, [2 * figure.view[0], 2 * figure.view[1] + 88]);
          assert.ok(figure.legend > 2000, `legend pixels: ${figure.legend}`);
          assert.ok(figure.title > 200, `title pixels: ${figure.title}`);
          assert.equal(figure.after, figure.view[0], 'the view is back to its size');
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test('Record renders every step of the playback into a WebM movie', async () => {
        const { page, errors } = await open([5 * 4, 4 * 4]);
        const movie = await page.evaluate(async () => {
          const blob = await window.canyonViewer.movie.record(2);
          const canvas = document.querySelector('#scene canvas');
          return {
            bytes: Array.from(new Uint8Array(await blob.arrayBuffer())),
            size: [canvas.width & ~1, canvas.height & ~1],
          };
        });
        const facts = readWebm(Buffer.from(movie.bytes));
        assert.ok(facts.ebml, 'an EBML (WebM) file');
        // three frames, two pictures each between them, and the last: 5
        assert.equal(facts.frames, 2 * (FRAMES - 1) + 1);
        assert.deepEqual([facts.width, facts.height], movie.size);
        // orbiting once: as many pictures, and the camera back where it was
        const orbit = await page.evaluate(async () => {
          const { movie, navigation } = window.canyonViewer;
          const before = navigation.camera();
          const blob = await movie.record(1, () => {}, 'orbit');
          return {
            bytes: Array.from(new Uint8Array(await blob.arrayBuffer())),
            before,
            after: navigation.camera(),
          };
        });
        assert.equal(readWebm(Buffer.from(orbit.bytes)).frames, FRAMES);
        for (const key of ['eye', 'target'])
          orbit.after[key].forEach((v, n) =>
            assert.ok(Math.abs(v - orbit.before[key][n]) < 1e-6, key),
          );
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test("the section at 2 m has the data's colours, the building cut out", async () => {
        const { page, errors } = await open([5 * 4, 4 * 4], 'ff', '&section=2');
        await page.waitForFunction(() => window.canyonViewer.section.image !== null, {
          timeout: 30000,
        });
        const section = await page.evaluate(() => ({
          layer: window.canyonViewer.section.layer,
          pixels: Array.from(window.canyonViewer.section.image.data),
          shown: document.getElementById('section').getAttribute('render'),
          range: window.canyonViewer.section.drawn.horizontal.range,
          map: window.canyonViewer.section.drawn.horizontal.map,
        }));
        assert.equal(section.layer, 0, '2 m lies in the first 4 m layer');
        assert.equal(section.shown, 'true');
        // (viridis over the section's own range: sections.test.js checks that range)
        assert.equal(section.map, 'viridis');
        const { range } = section;
        const pixel = (i, j) =>
          section.pixels.slice(4 * ((ny - 1 - j) * nx + i), 4 * ((ny - 1 - j) * nx + i) + 4);
        for (const [i, j] of [
          [0, 0],
          [3, 5],
          [9, 7],
        ]) {
          const expected = [...viridis((value(i, j, 0) - range[0]) / (range[1] - range[0])), 255];
          pixel(i, j).forEach((channel, c) =>
            assert.ok(
              Math.abs(channel - expected[c]) <= 3,
              `cell ${i},${j}: ${pixel(i, j)} vs ${expected}`,
            ),
          );
        }
        assert.deepEqual(pixel(6, 1), [40, 40, 40, 255], 'inside the building');
        assert.match(page.url(), /[?&]section=2\b/);
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test(
        'the vertical section across x has each layer at its height, the building cut out',
        async () => {
          // the plane of constant x = 26 m: cell column 6, which crosses the building
          const { page, errors } = await open([5 * 4, 4 * 4], 'ff', '&vsection=x:26');
          await page.waitForFunction(() => window.canyonViewer.section.vertical !== null, {
            timeout: 30000,
          });
          const vertical = await page.evaluate(() => ({
            size: [
              window.canyonViewer.section.vertical.width,
              window.canyonViewer.section.vertical.height,
            ],
            pixels: Array.from(window.canyonViewer.section.vertical.data),
            range: window.canyonViewer.section.drawn.vertical.range,
          }));
          // y across (ny columns), the layers down from the top (nz rows)
          assert.deepEqual(vertical.size, [ny, nz]);
          const { range } = vertical;
          const pixel = (c, r) => vertical.pixels.slice(4 * (r * ny + c), 4 * (r * ny + c) + 4);
          for (const [j, k] of [
            [0, 0],
            [5, 2],
            [7, 4],
          ]) {
            const expected = [...viridis((value(6, j, k) - range[0]) / (range[1] - range[0])), 255];
            pixel(j, nz - 1 - k).forEach((channel, c) =>
              assert.ok(
                Math.abs(channel - expected[c]) <= 3,
                `cell 6,${j},${k}: ${pixel(j, nz - 1 - k)}`,
              ),
            );
          }
          for (const k of [0, 1, 2])
            assert.deepEqual(pixel(1, nz - 1 - k), [40, 40, 40, 255], `building, layer ${k}`);
          assert.notDeepEqual(pixel(1, nz - 1 - 3), [40, 40, 40, 255], 'air above the building');
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test(
        "the slice view draws isolines and the building's outline at its level",
        async () => {
          const page = await browser.newPage();
          const errors = [];
          page.on('pageerror', (error) => errors.push(error.message));
          await page.goto(
            `${vite.origin}/slices.html?dataset=datasets/${path.basename(folder)}/dataset/`,
          );
          await page.waitForFunction(() => document.body.dataset.ready === 'true', {
            timeout: 60000,
          });
          const drawn = await page.evaluate(() => {
            const outline = document.querySelector('#contours path.footprint');
            const box = outline?.getBBox();
            return {
              isolines: document.querySelectorAll('#contours path.isoline').length,
              outline: box ? [box.x, box.y, box.width, box.height] : null,
              viewBox: document.getElementById('contours').getAttribute('viewBox'),
            };
          });
          assert.ok(drawn.isolines >= 1, `${drawn.isolines} isolines`);
          assert.equal(drawn.viewBox, `0 0 ${nx} ${ny}`);
          // cells 6..7 × 1..2 of the bottom level, north up: image columns 6..8, rows 5..7
          const [x, y, w, h] = drawn.outline;
          assert.ok(x >= 5.4 && x + w <= 8.6 && w >= 1, `outline x ${x}..${x + w}`);
          assert.ok(
            y >= ny - 3 - 0.6 && y + h <= ny - 1 + 0.6 && h >= 1,
            `outline y ${y}..${y + h}`,
          );
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test('over a building it names the building and its height', async () => {
        // the building's roof: cells 6..7 × 1..2, 12 m high
        // a clear volume: the ray goes on to the roof
        const { page, errors, centre } = await open([7 * 4, 2 * 4], '00');
        const result = await page.evaluate(([x, y]) => {
          const canvas = document.querySelector('#scene canvas');
          const box = canvas.getBoundingClientRect();
          const scale = canvas.width / box.width;
          return window.canyonViewer.probe.probeAt((x - box.left) * scale, (y - box.top) * scale);
        }, centre);
        assert.equal(result.kind, 'building');
        assert.equal(result.id, 'block-1');
        assert.equal(result.height, 12);
        assert.ok(Math.abs(result.position[2] - 12) < 0.1, `${result.position}`);
        assert.deepEqual(errors, []);
        await page.close();
      });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);

const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const palmStatic = sharedData('palm/urban_environment_static');
const PALM_FILL = -999999;
// the frame the probes look at (of 0 … 5)
const FRAME = 5;

/** theta of the PALM file at grid voxel (i, j, k) of frame t (file level k + 1: no ghost). */
async function palmTheta() {
  const { default: h5wasm } = await import('h5wasm/node');
  await h5wasm.ready;
  const h5 = new h5wasm.File(palm.file, 'r');
  try {
    const theta = h5.get('theta').value;
    return (i, j, k, t = 0) => theta[i + 20 * (j + 20 * (k + 1 + 62 * t))];
  } finally {
    h5.close();
  }
}

test(
  'on the PALM run a probe names a street, a section, the ground and a building, in metres, exactly',
  { skip: browserSkip || palm.skip || palmStatic.skip, timeout: 300000 },
  async () => {
    const out = path.join(REPOSITORY, `public/datasets/.probe-palm-${process.pid}`);
    process.on('exit', () => fs.rmSync(out, { recursive: true, force: true }));
    const dataset = convertOk(
      out,
      '--var',
      `theta=${palm.file}:theta`,
      '--buildings',
      palmStatic.file,
    );
    assert.equal(dataset.variables.theta.values, 'values.zarr/theta');
    const theta = await palmTheta();
    const vite = await startVite();
    const browser = await launchBrowser();
    try {
      // straight down at the crossing of the streets (cell 10, 10), the volume clear
      const street = [21, 21];
      const eye = geographicToWorld([...street, 200]);
      const query = new URLSearchParams({
        dataset: `datasets/${path.basename(out)}/`,
        camera: [...eye, ...geographicToWorld([...street, 0]), 0, 0, -1].join(','),
        tf: 'ffffff00'.repeat(18),
        // the last frame: by then the air near the ground differs from layer to layer
        t: String(FRAME),
      });
      const { page, errors } = await openViewer(browser, `${vite.origin}/?${query}`);
      // a probe at a point of the grid frame (metres), as a click there
      const probeAt = (point) =>
        page.evaluate(async (world) => {
          const x3dElement = document.querySelector('x3d');
          const canvas = document.querySelector('#scene canvas');
          const scale = canvas.width / canvas.getBoundingClientRect().width;
          const [x, y] = x3dElement.runtime.calcCanvasPos(...world);
          const result = await window.canyonViewer.probe.probeAt(x * scale, y * scale);
          return { result, text: document.getElementById('probe-result').textContent };
        }, geographicToWorld(point));
      const exact = (result, [i, j, k]) => {
        assert.deepEqual(result.voxel, [i, j, k]);
        assert.equal(result.exact, true);
        assert.equal(result.frame, FRAME);
        assert.ok(
          Math.abs(result.value - theta(i, j, k, FRAME)) <= 1e-4,
          `${result.value} against the file's ${theta(i, j, k, FRAME)}`,
        );
      };

      // a street: the clear volume lets the ray reach the ground; its lowest air is reported
      await page.mouse.click(...(await canvasCentre(page)));
      await page.waitForFunction(() => window.canyonViewer.probe.last !== null, { timeout: 30000 });
      const onStreet = await page.evaluate(() => ({
        result: window.canyonViewer.probe.last,
        text: document.getElementById('probe-result').textContent,
      }));
      assert.equal(onStreet.result.kind, 'volume');
      assert.equal(onStreet.result.rule, 'ground');
      assert.notEqual(theta(10, 10, 0, FRAME), PALM_FILL);
      // (a neighbouring layer's value, or the codes' (a step of 0.012 K), would be off)
      assert.ok(Math.abs(theta(10, 10, 0, FRAME) - theta(10, 10, 1, FRAME)) > 0.01);
      exact(onStreet.result, [10, 10, 0]);
      near2(onStreet.result.position, [21, 21, 1], 0.3);
      assert.match(onStreet.text, /theta = 27\d\.\d{3,4} K/);
      assert.match(onStreet.text, /lowest air above the ground/);
      assert.match(onStreet.text, /at x 2\d\.\d m, y 2\d\.\d m, 1\.0 m above the ground/);

      // a building's roof: block-2, 30 m high, at x 30..40, y 0..10
      const roof = await probeAt([35, 5, 30]);
      assert.equal(roof.result.kind, 'building');
      assert.equal(roof.result.id, 'block-2');
      assert.equal(roof.result.height, 30);
      near2(roof.result.position, [35, 5, 30], 0.6);
      assert.match(roof.text, /building block-2, 30 m high/);

      // the ground beyond the grid (it starts at x = 0), the ray never in the volume's box
      const ground = await probeAt([-60, 20, 0]);
      assert.equal(ground.result.kind, 'ground');
      near2(ground.result.position, [-60, 20, 0], 1);
      assert.match(ground.text, /^the ground/);
      assert.match(ground.text, /at x -(59|60)\.\d m, y (19|20)\.\d m, 0\.0 m above the ground/);

      // the horizontal section at 5 m (the layer of 4..6 m, zu_3d 5), switched on in the layers
      await page.evaluate(() => {
        const box = document.getElementById('layer-section');
        document.getElementById('section-height').value = '5';
        box.checked = true;
        box.dispatchEvent(new Event('change'));
      });
      await page.waitForFunction(() => window.canyonViewer.section.image !== null, {
        timeout: 30000,
      });
      const section = await probeAt([...street, 5]);
      assert.equal(section.result.kind, 'section');
      assert.equal(section.result.section, 'horizontal');
      exact(section.result, [10, 10, 2]);
      near2(section.result.position, [21, 21, 5], 0.3);
      assert.match(section.text, /on the horizontal section at 5\.0 m/);
      assert.match(section.text, /5\.0 m above the ground/);
      // at 4 m, halfway between the layers centred at 3 and 5 m: the value the section draws
      // there, interpolated between their exact values
      await page.evaluate(() => {
        const input = document.getElementById('section-height');
        input.value = '4';
        input.dispatchEvent(new Event('change'));
      });
      await page.waitForFunction(
        () => window.canyonViewer.section.drawn?.horizontal?.sample?.rule === 'between',
        { timeout: 30000 },
      );
      const between = await probeAt([...street, 4]);
      assert.equal(between.result.kind, 'section');
      const halfway = (theta(10, 10, 1, FRAME) + theta(10, 10, 2, FRAME)) / 2;
      assert.ok(
        Math.abs(between.result.value - halfway) <= 1e-4,
        `${between.result.value} against the layers' mean ${halfway}`,
      );
      for (const { text } of [onStreet, roof, ground, section])
        assert.doesNotMatch(text, /voxel|no id/);
      assert.deepEqual(errors, []);
      await page.close();
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);

/** The centre of the 3D view's canvas (page pixels): the camera's target. */
function canvasCentre(page) {
  return page.evaluate(() => {
    const box = document.querySelector('#scene canvas').getBoundingClientRect();
    return [box.left + box.width / 2, box.top + box.height / 2];
  });
}

/** Each coordinate within `tolerance` metres. */
function near2(actual, expected, tolerance) {
  expected.forEach((value, axis) =>
    assert.ok(
      Math.abs(actual[axis] - value) <= tolerance,
      `${actual} against ${expected} (axis ${axis})`,
    ),
  );
}
