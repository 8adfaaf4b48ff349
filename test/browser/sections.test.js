// The sections of the sample district in headless Chromium: a press on a plane in the 3D view and
// a drag move it to the metres under the pointer (the camera staying put), on the grid as it is
// and turned on the map; a section between two layer centres (or two cells' centres) holds the
// frame's decoded values interpolated between them, on even and uneven layers, and its title and
// colour bar say so; the colours are the sections' own (2nd–98th percentile of what they hold,
// viridis, or a diverging map white at 0 for signed values); the 2D map beside the view has those
// colours at known cells, its own colour bar, labelled isolines, the buildings' footprints, the
// wind as arrows (a known wind: their count and directions), the probe ringed and a readout in
// units; on the real PALM run (../shared/data/palm, skipped without it) the same against the
// file's own values; and golden images of the sections in the scene and of the map (test/golden,
// budget in test/golden/budget.json).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { convertOk } from '../helpers/runTool.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { assertGolden } from '../helpers/golden.js';
import { makeSample } from '../../tools/sample.js';
import { unpackAtlas } from '../../src/shared/atlasLayout.js';
import { decodeValue, encodeValue, quantisationError } from '../../src/shared/valueEncoding.js';
import { atlasPixel } from '../../src/shared/atlasLayout.js';
import { viridis } from '../../src/shared/colorMap.js';
import { fromGridFrame } from '../../src/shared/gridRotation.js';
import { geographicToWorld } from '../../src/shared/viewpoint.js';

const SAMPLE = path.join(REPOSITORY, 'public/datasets/sample');
// under public/datasets (git-ignored), so that the dev server serves them
const VARIANTS = path.join(REPOSITORY, `public/datasets/.sections-${process.pid}`);
const output = path.join(REPOSITORY, 'test/output');

/**
 * The sample again as `public/datasets/.sections-PID/NAME`: its files linked, dataset.json
 * changed by `edit(dataset)`, and `write(folder)` writing files of its own in place of the
 * sample's top-level entries it names (`replaced`).
 */
function sampleVariant(name, edit, { replaced = [], write = () => {} } = {}) {
  const folder = path.join(VARIANTS, name);
  fs.mkdirSync(folder, { recursive: true });
  for (const entry of fs.readdirSync(SAMPLE))
    if (entry !== 'dataset.json' && !replaced.includes(entry))
      fs.symlinkSync(path.join(SAMPLE, entry), path.join(folder, entry));
  const dataset = JSON.parse(fs.readFileSync(path.join(SAMPLE, 'dataset.json'), 'utf8'));
  edit(dataset);
  fs.writeFileSync(path.join(folder, 'dataset.json'), JSON.stringify(dataset));
  write(folder);
  return { folder: `${path.basename(VARIANTS)}/${name}`, dataset };
}

/** The page pixel (CSS) where a grid point (metres) is drawn, by x3dom's own projection. */
function pixelOf(page, [x, y, z], rotation) {
  const world = geographicToWorld([...fromGridFrame([x, y], rotation), z]);
  return page.evaluate((point) => {
    const canvas = document.querySelector('#scene canvas');
    const viewarea = document.getElementById('scene').runtime.canvas.doc._viewarea;
    const clip = viewarea
      .getWCtoCCMatrix()
      .multFullMatrixPnt(new window.x3dom.fields.SFVec3f(...point));
    const box = canvas.getBoundingClientRect();
    return [box.left + ((clip.x + 1) / 2) * box.width, box.top + ((1 - clip.y) / 2) * box.height];
  }, world);
}

/** Presses at one grid point and releases at another (see `dragPixels`). */
async function drag(page, from, to, rotation) {
  await dragPixels(page, await pixelOf(page, from, rotation), await pixelOf(page, to, rotation));
}

/** Presses at a page pixel and releases at another, in steps as a hand would, Shift held or not. */
async function dragPixels(page, start, end, shift = false) {
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.move(...start);
  await page.mouse.down();
  for (let step = 1; step <= 8; step++)
    await page.mouse.move(...start.map((value, a) => value + ((end[a] - value) * step) / 8));
  await page.mouse.up();
  if (shift) await page.keyboard.up('Shift');
  // the last picture drawn
  await page.evaluate(() => window.canyonViewer.section.update());
}

/**
 * A page pixel well inside a building that stands in front of the plane y = `metres` (the
 * sample's grid, not turned): inside the plane's outline on screen, x3dom's pick there and 4
 * pixels around is a building (a shape of the inlined buildings.x3d, another document).
 */
function buildingOverPlane(page, metres) {
  return page.evaluate((y0) => {
    const scene = document.getElementById('scene');
    const canvas = scene.querySelector('canvas');
    const project = scene.runtime.canvas.doc._viewarea.getWCtoCCMatrix();
    const outline = [
      [0, 0],
      [1000, 0],
      [1000, 100],
      [0, 100],
    ].map(([x, z]) => {
      const clip = project.multFullMatrixPnt(new window.x3dom.fields.SFVec3f(x, z, -y0));
      return [((clip.x + 1) / 2) * canvas.width, ((1 - clip.y) / 2) * canvas.height];
    });
    const inside = ([x, y]) =>
      outline.filter(([xa, ya], n) => {
        const [xb, yb] = outline[(n + 1) % 4];
        return ya > y !== yb > y && x < ((xb - xa) * (y - ya)) / (yb - ya) + xa;
      }).length %
        2 ===
      1;
    const building = (x, y) => {
      const { pickObject } = scene.runtime.shootRay(x, y);
      return Boolean(pickObject) && pickObject.ownerDocument !== document;
    };
    const box = canvas.getBoundingClientRect();
    for (let y = 0; y < canvas.height; y += 4)
      for (let x = 0; x < canvas.width; x += 8)
        if (inside([x, y]) && [-4, 0, 4].every((d) => building(x + d, y) && building(x, y + d)))
          return [box.left + x, box.top + y];
    return null;
  }, metres);
}

/** A frame of the sample's variable as values (NaN missing), from its atlas PNG as the viewer reads it. */
function sampleValues(dataset, name = 'temperature', t = 0) {
  const entry = dataset.variables[name];
  const png = PNG.sync.read(fs.readFileSync(path.join(SAMPLE, entry.frames[t])));
  const codes = unpackAtlas(png.data, dataset.atlas, 4, 1);
  const [nx, ny] = dataset.grid.dimensions;
  return (i, j, k) => {
    const code = codes[i + nx * (j + ny * k)];
    return code === 0 ? NaN : decodeValue(code, entry.range);
  };
}

/**
 * A value between two cells' (a lower and an upper layer, or column) at `weight` of the way up:
 * linear when both are there; where one is missing (a building), the other where the plane
 * passes through it (`inUpper`: the plane lies in the upper cell's span), else missing.
 */
function between(lower, upper, weight, inUpper) {
  const [hasLower, hasUpper] = [lower, upper].map((value) => !Number.isNaN(value));
  if (hasLower && hasUpper) return lower + weight * (upper - lower);
  if (hasUpper && inUpper) return upper;
  if (hasLower && !inUpper) return lower;
  return NaN;
}

/** The horizontal section expected of `value(i, j, k)` between layers k, k + 1 at `weight`. */
function expectedHorizontal(value, [nx, ny], k, weight, inUpper) {
  return Float32Array.from({ length: nx * ny }, (_, n) =>
    between(
      value(n % nx, Math.floor(n / nx), k),
      value(n % nx, Math.floor(n / nx), k + 1),
      weight,
      inUpper,
    ),
  );
}

/** The 2nd and 98th percentiles of the values (numpy's linear ones), missing left out. */
function robustRange(...arrays) {
  const sorted = arrays
    .flatMap((values) => Array.from(values))
    .filter((value) => !Number.isNaN(value))
    .sort((a, b) => a - b);
  return [2, 98].map((p) => {
    const at = ((sorted.length - 1) * p) / 100;
    const below = Math.floor(at);
    return (
      sorted[below] +
      (at - below) * (sorted[Math.min(sorted.length - 1, below + 1)] - sorted[below])
    );
  });
}

/** Asserts that two arrays of values agree within `tolerance`, missing where missing. */
function assertValues(actual, expected, tolerance, what) {
  assert.equal(actual.length, expected.length, what);
  let missing = 0;
  for (let n = 0; n < expected.length; n++) {
    if (Number.isNaN(expected[n])) {
      missing++;
      assert.ok(actual[n] === null || Number.isNaN(actual[n]), `${what}: cell ${n} is missing`);
    } else
      assert.ok(
        Math.abs(actual[n] - expected[n]) <= tolerance,
        `${what}: cell ${n}, ${actual[n]} against ${expected[n]}`,
      );
  }
  assert.ok(missing > 0 && missing < expected.length, `${what}: some cells missing, not all`);
}

/** The section map's and the view's colour bars: their names and tick values. */
function colourBars(page) {
  return page.evaluate(() => {
    const ticks = (id) =>
      [...document.querySelectorAll(`#${id} .tick`)].map((tick) => tick.textContent);
    const middle = (id) => {
      const canvas = document.getElementById(id);
      return Array.from(
        canvas.getContext('2d').getImageData(canvas.width / 2, canvas.height / 2, 1, 1).data,
      );
    };
    return {
      name: document.getElementById('section-legend-name').textContent,
      ticks: ticks('section-legend-ticks'),
      middle: middle('section-legend'),
      mapName: document.getElementById('section-map-bar-name').textContent,
      mapTicks: ticks('section-map-ticks'),
      mapMiddle: middle('section-map-colours'),
      title: document.getElementById('section-map-title').textContent,
    };
  });
}

/**
 * Writes the sample's wind frames again in `folder`/wind as a known wind: u 2 m/s, v 1.5 m/s in
 * the western half (i < 125) and −1.5 m/s in the eastern, w 0, missing in the buildings (where
 * the temperature is); one picture for every frame.
 */
function writeKnownWind(folder, dataset) {
  const { range } = dataset.variables.wind;
  const temperature = sampleValues(dataset);
  const [nx, ny, nz] = dataset.grid.dimensions;
  const png = PNG.sync.read(fs.readFileSync(path.join(SAMPLE, dataset.variables.wind.frames[0])));
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const [column, row] = atlasPixel(dataset.atlas, i, j, k);
        const p = 4 * (row * png.width + column);
        const codes = Number.isNaN(temperature(i, j, k))
          ? [0, 0, 0]
          : [2, i < nx / 2 ? 1.5 : -1.5, 0].map((value) => encodeValue(value, range));
        png.data.set(codes, p);
      }
  fs.mkdirSync(path.join(folder, 'wind'));
  const first = path.join(folder, dataset.variables.wind.frames[0]);
  fs.writeFileSync(first, PNG.sync.write(png));
  for (const frame of dataset.variables.wind.frames.slice(1))
    fs.symlinkSync(first, path.join(folder, frame));
}

const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const palmStatic = sharedData('palm/urban_environment_static');
const PALM_FILL = -999999;
// the frame looked at (of 0 … 5): by then the air near the ground differs from layer to layer
const PALM_FRAME = 5;

/** The PALM file's variables at grid voxel (i, j, k) of frame t (file level k + 1), NaN missing. */
async function palmVariables(names) {
  const { default: h5wasm } = await import('h5wasm/node');
  await h5wasm.ready;
  const h5 = new h5wasm.File(palm.file, 'r');
  try {
    const values = Object.fromEntries(names.map((name) => [name, h5.get(name).value]));
    return (name, i, j, k, t) => {
      const value = values[name][i + 20 * (j + 20 * (k + 1 + 62 * t))];
      return value === PALM_FILL ? NaN : value;
    };
  } finally {
    h5.close();
  }
}

/** Resolves once x3dom has every texture in (the section pictures are data URLs) and has drawn. */
function texturesIn(page) {
  return page
    .waitForFunction(
      () => document.getElementById('scene').runtime.canvas.doc.downloadCount === 0,
      { timeout: 30000 },
    )
    .then(() =>
      page.evaluate(
        () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
      ),
    );
}

test(
  'sections: dragged in the view, drawn as a map, golden images',
  { skip: browserSkip, timeout: 600000 },
  async (t) => {
    if (!fs.existsSync(path.join(SAMPLE, 'dataset.json'))) await makeSample({ quiet: true });
    const dataset = JSON.parse(fs.readFileSync(path.join(SAMPLE, 'dataset.json'), 'utf8'));
    process.on('exit', () => fs.rmSync(VARIANTS, { recursive: true, force: true }));
    const turned = sampleVariant('turned', (variant) => (variant.grid.rotation = 30));
    const vite = await startVite();
    const browser = await launchBrowser();
    const version = await browser.version();
    const open = (folder, query) =>
      openViewer(browser, `${vite.origin}/?dataset=datasets/${folder}/&${query}`, {
        width: 1280,
        height: 800,
      });
    try {
      for (const [folder, rotation] of [
        ['sample', 0],
        [turned.folder, 30],
      ])
        await t.test(`a drag moves the vertical section (grid turned ${rotation}°)`, async () => {
          const { page, errors } = await open(folder, 'vsection=x:500&hide=wind');
          await page.waitForFunction(() => window.canyonViewer.section.vertical !== null);
          const camera = await page.evaluate(() => window.canyonViewer.navigation.camera());
          // a point of the plane over the street along the grid's south edge, to 620 m
          await drag(page, [500, 20, 30], [620, 20, 30], rotation);
          const after = await page.evaluate(() => ({
            at: Number(document.getElementById('vsection-at').value),
            camera: window.canyonViewer.navigation.camera(),
            map: window.canyonViewer.sectionMap.current?.kind ?? null,
            metres: window.canyonViewer.sectionMap.current?.metres ?? null,
            probed: window.canyonViewer.probe.last,
            dragging: window.canyonViewer.section.dragging,
          }));
          assert.ok(Math.abs(after.at - 620) <= 4, `at ${after.at} m, not 620 ± 4`);
          assert.deepEqual(after.camera, camera, 'the camera stays put');
          assert.equal(after.probed, null, 'a drag is no probe');
          assert.equal(after.dragging, false);
          // the picture is the column under the new position, and the map shows it
          assert.equal(after.map, 'vertical');
          assert.equal(after.metres, after.at);
          await page.waitForFunction(
            (at) => decodeURIComponent(location.search).includes(`vsection=x:${at}`),
            {},
            after.at,
          );
          assert.deepEqual(errors, []);
          await page.close();
        });

      await t.test(
        'a drag moves the horizontal section up to the height under the pointer',
        async () => {
          const { page, errors } = await open('sample', 'section=2&hide=wind');
          await page.waitForFunction(() => window.canyonViewer.section.image !== null);
          await drag(page, [300, 20, 2], [300, 20, 14], 0);
          const after = await page.evaluate(() => ({
            height: Number(document.getElementById('section-height').value),
            layer: window.canyonViewer.section.layer,
          }));
          assert.ok(Math.abs(after.height - 14) <= 2, `at ${after.height} m, not 14 ± 2`);
          assert.equal(after.layer, Math.floor(after.height / 4), 'the layer holding the height');
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test(
        'Shift-drag, or a drag from a building before the plane, turns the view',
        async () => {
          const { page, errors } = await open('sample', 'vsection=y:400&hide=wind');
          await page.waitForFunction(() => window.canyonViewer.section.vertical !== null);
          const state = () =>
            page.evaluate(() => ({
              at: document.getElementById('vsection-at').value,
              camera: window.canyonViewer.navigation.camera(),
            }));
          const onPlane = await pixelOf(page, [40, 400, 40], 0);
          const picked = await page.evaluate(([x, y]) => {
            const scene = document.getElementById('scene');
            const box = scene.querySelector('canvas').getBoundingClientRect();
            const { pickObject } = scene.runtime.shootRay(x - box.left, y - box.top);
            return document.getElementById('vsection').contains(pickObject);
          }, onPlane);
          assert.ok(picked, 'the plane is what lies under the press');
          const before = await state();
          await dragPixels(page, onPlane, [onPlane[0] + 60, onPlane[1]], true);
          const shifted = await state();
          assert.equal(shifted.at, before.at, 'Shift leaves the plane');
          assert.notDeepEqual(shifted.camera, before.camera, 'Shift-drag turns the view');
          const building = await buildingOverPlane(page, 400);
          assert.ok(building, 'a building stands before the plane');
          await dragPixels(page, building, [building[0] + 60, building[1] - 20]);
          const after = await state();
          assert.equal(after.at, before.at, 'the building, not the plane, was pressed');
          assert.notDeepEqual(after.camera, shifted.camera, 'the view turns');
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test(
        'between layer centres: interpolated values, the sections’ own colours, labelled isolines',
        async () => {
          const value = sampleValues(dataset);
          const [nx, ny] = dataset.grid.dimensions;
          const opaque = `tf=${'ffffffff'.repeat(18)}&opacity=1`;
          const { page, errors } = await open('sample', `section=3&hide=wind&${opaque}`);
          await page.waitForFunction(() => window.canyonViewer.sectionMap.current !== null);
          // 3 m: a quarter of the way from layer 0's centre (2 m) to layer 1's (6 m), in layer 0
          const expected = expectedHorizontal(value, [nx, ny], 0, 0.25, false);
          const drawn = await page.evaluate(() => {
            const { current, contours } = window.canyonViewer.sectionMap;
            return {
              values: Array.from(current.values, (v) => (Number.isNaN(v) ? null : v)),
              range: current.range,
              map: current.map,
              labels: contours.labels,
              thresholds: contours.thresholds,
              texts: [...document.querySelectorAll('#section-map-labels .isoline-label')].map(
                (label) => [label.dataset.value, label.textContent],
              ),
            };
          });
          assertValues(drawn.values, expected, 1e-4, 'the section at 3 m');
          // the sections' own range: the 2nd–98th percentile of what they hold, viridis
          const range = robustRange(expected);
          drawn.range.forEach((end, n) =>
            assert.ok(Math.abs(end - range[n]) < 1e-4, `${drawn.range}`),
          );
          assert.equal(drawn.map, 'viridis');
          const whole = dataset.variables.temperature.range;
          assert.ok(
            range[0] > whole[0] + 0.5 && range[1] < whole[1] - 0.5,
            'narrower than the run’s',
          );
          const bars = await colourBars(page);
          assert.equal(bars.name, 'section at 3 m (interpolated from 2 and 6 m): temperature (K)');
          assert.equal(
            bars.title,
            'Section at 3 m, interpolated between layers 0 and 1 (centres 2 and 6 m)',
          );
          assert.deepEqual(bars.mapTicks, bars.ticks, 'the map’s bar is the view’s');
          assert.match(bars.mapName, /^temperature \(K\): the sections' 2nd–98th percentile/);
          const ticks = bars.ticks.map((tick) => Number(tick.replace(/ K$/, '')));
          assert.ok(ticks.length >= 3, `${bars.ticks}`);
          assert.ok(
            ticks.every((tick) => tick >= range[0] && tick <= range[1]),
            `${ticks} in ${range}`,
          );
          assert.ok(ticks.at(-1) - ticks[0] >= (range[1] - range[0]) / 2, 'ticks span the range');
          // isolines with their values printed on them, each where its line runs
          assert.ok(drawn.labels.length >= 3, `${drawn.labels.length} labels`);
          assert.equal(drawn.texts.length, drawn.labels.length);
          for (const [n, { value: at, x, y }] of drawn.labels.entries()) {
            assert.ok(drawn.thresholds.includes(at));
            assert.equal(Number(drawn.texts[n][1]), at, `label ${drawn.texts[n]}`);
            // the four cells about the label (image order: y down from the north) bracket it
            const [i, row] = [Math.floor(x - 0.5), Math.floor(y - 0.5)];
            const around = [0, 1].flatMap((di) =>
              [0, 1].map((dj) => drawn.values[i + di + nx * (ny - 1 - (row + dj))]),
            );
            assert.ok(
              Math.min(...around) <= at && Math.max(...around) >= at,
              `${at} at ${x}, ${y}: ${around}`,
            );
          }
          const street = [10, 10];
          const building = [...Array(nx * ny).keys()]
            .map((n) => [n % nx, Math.floor(n / nx)])
            .find(([i, j]) => Number.isNaN(value(i, j, 0)));
          const map = await page.evaluate(
            (cells) => {
              const canvas = document.getElementById('section-map-image');
              const context = canvas.getContext('2d');
              return {
                size: [canvas.width, canvas.height],
                pixels: cells.map(([i, j]) =>
                  Array.from(context.getImageData(i, canvas.height - 1 - j, 1, 1).data),
                ),
                isolines: document.querySelectorAll('#section-map-lines path.isoline').length,
                footprints: document.querySelectorAll('#section-map-lines path.footprint').length,
                shown: !document.getElementById('section-map-box').hidden,
              };
            },
            [street, building],
          );
          assert.ok(map.shown);
          assert.deepEqual(map.size, [nx, ny]);
          const colour = [
            ...viridis((expected[street[0] + nx * street[1]] - range[0]) / (range[1] - range[0])),
            255,
          ];
          map.pixels[0].forEach((channel, c) =>
            assert.ok(Math.abs(channel - colour[c]) <= 3, `${map.pixels[0]} vs ${colour}`),
          );
          assert.deepEqual(map.pixels[1], [40, 40, 40, 255], `building cell ${building}`);
          assert.ok(map.isolines >= 1, `${map.isolines} isolines`);
          assert.equal(map.footprints, 1, 'the footprints path');
          // a probe at the view's centre: the map rings its cell
          const probe = await page.evaluate(async () => {
            const canvas = document.querySelector('#scene canvas');
            const result = await window.canyonViewer.probe.probeAt(
              canvas.width / 2,
              canvas.height / 2,
            );
            return {
              position: result?.position ?? null,
              cell: window.canyonViewer.sectionMap.probeCell,
              marker: !document.getElementById('section-map-probe').hidden,
            };
          });
          assert.ok(probe.position, 'the probe finds something at the centre');
          assert.deepEqual(probe.cell, [
            Math.floor(probe.position[0] / 4),
            Math.floor(probe.position[1] / 4),
          ]);
          assert.ok(probe.marker, 'the ring shows');
          // the readout over the street cell, in kelvin
          const box = await page.evaluate(() => {
            const { left, top, width, height } = document
              .getElementById('section-map-plot')
              .getBoundingClientRect();
            return { left, top, width, height };
          });
          await page.mouse.move(
            box.left + ((street[0] + 0.5) / nx) * box.width,
            box.top + (1 - (street[1] + 0.5) / ny) * box.height,
          );
          const text = await page.evaluate(
            () => document.getElementById('section-map-readout').textContent,
          );
          assert.match(text, /^x 4\d m, y 4\d m: 30\d(\.\d+)? K$/);
          // a vertical section across x at 401 m: between the cells at 398 and 402 m, in the latter
          const across = await page.evaluate(async () => {
            const box = document.getElementById('layer-vsection');
            document.getElementById('vsection-axis').value = 'x';
            document.getElementById('vsection-at').value = '401';
            box.checked = true;
            box.dispatchEvent(new Event('change'));
            await window.canyonViewer.section.update();
            const { vertical, horizontal } = window.canyonViewer.section.drawn;
            return {
              values: Array.from(vertical.values, (v) => (Number.isNaN(v) ? null : v)),
              size: [vertical.width, vertical.height],
              range: vertical.range,
              both: horizontal.range,
              name: document.getElementById('section-legend-name').textContent,
            };
          });
          const nz = dataset.grid.dimensions[2];
          assert.deepEqual(across.size, [ny, nz]);
          const expectedAcross = Float32Array.from({ length: ny * nz }, (_, n) =>
            between(
              value(99, n % ny, Math.floor(n / ny)),
              value(100, n % ny, Math.floor(n / ny)),
              0.75,
              true,
            ),
          );
          assertValues(across.values, expectedAcross, 1e-4, 'the vertical section at x 401 m');
          // one range for both sections: the percentiles of what they hold together
          const both = robustRange(expected, expectedAcross);
          across.range.forEach((end, n) =>
            assert.ok(Math.abs(end - both[n]) < 1e-4, `${across.range}`),
          );
          assert.deepEqual(across.both, across.range);
          assert.equal(
            across.name,
            'section at 3 m (interpolated from 2 and 6 m), vertical section across x at 401 m (interpolated from 398 and 402 m): temperature (K)',
          );
          // another frame: the map follows
          await page.evaluate(() => window.canyonViewer.time.seek(3));
          await page.waitForFunction(() => window.canyonViewer.sectionMap.frame === 3);
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test(
        'on uneven layers, between their centres; below the first, as it is',
        async () => {
          // layers 1, 2, 3 m thick, then 4 m: centres 0.5, 2, 4.5, 8, 12 … m
          const levels = [0.5, 2, 4.5, ...Array.from({ length: 22 }, (_, k) => 8 + 4 * k)];
          const uneven = sampleVariant('uneven', (variant) => (variant.grid.levels = levels));
          const value = sampleValues(dataset);
          const [nx, ny] = dataset.grid.dimensions;
          const { page, errors } = await open(uneven.folder, 'section=3.25&hide=wind');
          await page.waitForFunction(() => window.canyonViewer.sectionMap.current !== null);
          const read = () =>
            page.evaluate(() => {
              const { current } = window.canyonViewer.sectionMap;
              return {
                values: Array.from(current.values, (v) => (Number.isNaN(v) ? null : v)),
                title: document.getElementById('section-map-title').textContent,
                name: document.getElementById('section-legend-name').textContent,
              };
            });
          // 3.25 m: halfway from layer 1's centre (2 m) to layer 2's (4.5 m), inside layer 2 (3..6 m)
          const drawn = await read();
          assertValues(
            drawn.values,
            expectedHorizontal(value, [nx, ny], 1, 0.5, true),
            1e-4,
            'at 3.25 m',
          );
          assert.equal(
            drawn.title,
            'Section at 3.25 m, interpolated between layers 1 and 2 (centres 2 and 4.5 m)',
          );
          assert.equal(
            drawn.name,
            'section at 3.25 m (interpolated from 2 and 4.5 m): temperature (K)',
          );
          // 0.2 m, below layer 0's centre: layer 0 as it is, and said so
          await page.evaluate(async () => {
            const input = document.getElementById('section-height');
            input.value = '0.2';
            input.dispatchEvent(new Event('change'));
            await window.canyonViewer.section.update();
          });
          const low = await read();
          assertValues(
            low.values,
            expectedHorizontal(value, [nx, ny], 0, 0, false),
            1e-4,
            'at 0.2 m',
          );
          assert.equal(low.title, 'Section at 0.2 m: layer 0 as it is, below its centre (0.5 m)');
          assert.equal(
            low.name,
            'section at 0.2 m (the lowest layer, centre 0.5 m): temperature (K)',
          );
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test('signed values: a diverging map, symmetric about 0, white at 0', async () => {
        // the sample's codes over −3..3 K: a temperature difference of two scenarios
        const signed = sampleVariant('signed', (variant) => {
          variant.variables.temperature.range = [-3, 3];
          variant.variables.temperature.longName = 'difference of two scenarios';
        });
        const { page, errors } = await open(signed.folder, 'section=2&hide=wind');
        await page.waitForFunction(() => window.canyonViewer.sectionMap.current !== null);
        const drawn = await page.evaluate(() => {
          const { current } = window.canyonViewer.sectionMap;
          const values = current.values;
          // the cell nearest 0 and its colour on the map
          let nearest = 0;
          for (let n = 0; n < values.length; n++)
            if (Math.abs(values[n]) < Math.abs(values[nearest])) nearest = n;
          const canvas = document.getElementById('section-map-image');
          const [i, j] = [nearest % current.width, Math.floor(nearest / current.width)];
          const pixel = canvas.getContext('2d').getImageData(i, current.height - 1 - j, 1, 1).data;
          return {
            range: current.range,
            map: current.map,
            zero: values[nearest],
            pixel: Array.from(pixel),
          };
        });
        assert.equal(drawn.map, 'RdBu_r');
        assert.equal(drawn.range[0], -drawn.range[1]);
        assert.ok(Math.abs(drawn.zero) < 0.05, `the value nearest 0: ${drawn.zero}`);
        const bars = await colourBars(page);
        for (const colour of [drawn.pixel, bars.middle, bars.mapMiddle])
          colour
            .slice(0, 3)
            .forEach((channel) => assert.ok(channel >= 235, `${colour}: white at 0`));
        assert.match(bars.mapName, /symmetric about 0/);
        const ticks = bars.ticks.map((tick) => Number(tick.replace(/ K$/, '')));
        assert.ok(ticks.includes(0) && ticks[0] < 0 && ticks.at(-1) > 0, `${bars.ticks}`);
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test(
        'the wind as arrows: a known wind gives their count and directions',
        async () => {
          const windy = sampleVariant('windy', () => {}, {
            replaced: ['wind'],
            write: (folder) => writeKnownWind(folder, dataset),
          });
          const value = sampleValues(dataset);
          const [nx, ny] = dataset.grid.dimensions;
          const { range } = dataset.variables.wind;
          const { page, errors } = await open(windy.folder, 'section=3&hide=wind');
          await page.waitForFunction(() => window.canyonViewer.sectionMap.quiver !== null);
          const quiver = await page.evaluate(() => {
            const { quiver: drawn } = window.canyonViewer.sectionMap;
            return {
              stride: drawn.stride,
              reference: drawn.reference,
              arrows: drawn.arrows,
              paths: [...document.querySelectorAll('#section-map-wind path.wind-arrow')].map(
                (arrow) => arrow.getAttribute('d'),
              ),
              key: document.getElementById('section-map-key-speed').textContent,
              keyShown: !document.getElementById('section-map-key').hidden,
            };
          });
          const { stride } = quiver;
          assert.ok(stride >= 8 && stride <= 20, `an arrow every ${stride} cells`);
          // an arrow at each sampled cell in the air at 3 m (layer 0 there: 3 m lies in it)
          const cells = [];
          for (let j = Math.floor(stride / 2); j < ny; j += stride)
            for (let i = Math.floor(stride / 2); i < nx; i += stride)
              if (!Number.isNaN(value(i, j, 0))) cells.push([i, j]);
          assert.equal(quiver.arrows.length, cells.length);
          assert.equal(quiver.paths.length, cells.length);
          const [u, west, east] = [2, 1.5, -1.5].map((v) =>
            decodeValue(encodeValue(v, range), range),
          );
          for (const [n, [i, j]] of cells.entries()) {
            const arrow = quiver.arrows[n];
            assert.deepEqual([arrow.x, arrow.y], [4 * i + 2, 4 * j + 2]);
            assert.ok(
              Math.abs(arrow.u - u) < 1e-5 && Math.abs(arrow.v - (i < nx / 2 ? west : east)) < 1e-5,
            );
            // the shaft from its tail to its tip: east, and north (up, y less) in the west
            const [x0, y0, x1, y1] = quiver.paths[n]
              .match(/-?[\d.]+/g)
              .slice(0, 4)
              .map(Number);
            assert.ok(x1 > x0, 'downwind: east');
            assert.ok(
              i < nx / 2 ? y1 < y0 : y1 > y0,
              `cell ${i}, ${j}: north in the west, south in the east`,
            );
            assert.ok(Math.abs((y0 - y1) / (x1 - x0) - arrow.v / arrow.u) < 1e-2, 'along the wind');
          }
          assert.equal(quiver.reference, 2);
          assert.ok(quiver.keyShown);
          assert.match(quiver.key, /^2 m\/s, the wind at the section's height/);
          assert.deepEqual(errors, []);
          await page.close();
        },
      );

      await t.test(
        'the PALM run: the file’s values between its layers, its wind as arrows, w diverging',
        { skip: palm.skip || palmStatic.skip },
        async () => {
          const out = path.join(VARIANTS, 'palm');
          const converted = convertOk(
            out,
            ...['theta', 'u', 'v', 'w'].flatMap((name) => [
              '--var',
              `${name}=${palm.file}:${name}`,
            ]),
            ...['--var', `updraft=${palm.file}:w`, '--wind', 'u,v,w', '--no-anomaly'],
            ...['--buildings', palmStatic.file],
          );
          const file = await palmVariables(['theta', 'u', 'v', 'w']);
          // 4 m above the ground: halfway between the layers centred at 3 m and 5 m (file levels
          // zu_3d 3 and 5: the layers 1 and 2 once the ghost level is dropped), the last frame
          const expected = (name) =>
            expectedHorizontal(
              (i, j, k) => file(name, i, j, k, PALM_FRAME),
              [20, 20],
              1,
              0.5,
              false,
            );
          const query = `variable=theta&section=4&t=${PALM_FRAME}&hide=wind`;
          const { page, errors } = await open(`${path.basename(VARIANTS)}/palm`, query);
          await page.waitForFunction(() => window.canyonViewer.sectionMap.quiver !== null);
          const drawn = await page.evaluate(() => {
            const { current, quiver } = window.canyonViewer.sectionMap;
            return {
              values: Array.from(current.values, (v) => (Number.isNaN(v) ? null : v)),
              arrows: quiver.arrows,
              stride: quiver.stride,
              title: document.getElementById('section-map-title').textContent,
            };
          });
          const theta = converted.variables.theta.range;
          assertValues(
            drawn.values,
            expected('theta'),
            quantisationError(theta) + 1e-4,
            'theta at 4 m',
          );
          assert.equal(
            drawn.title,
            'Section at 4 m, interpolated between layers 1 and 2 (centres 3 and 5 m)',
          );
          // the arrows: the file's u and v between the same layers, to the codes' step
          const [u, v] = [expected('u'), expected('v')];
          const step = quantisationError(converted.variables.wind.range) + 1e-4;
          assert.ok(drawn.arrows.length >= 4, `${drawn.arrows.length} arrows`);
          for (const arrow of drawn.arrows) {
            const n = (arrow.x - 1) / 2 + 20 * ((arrow.y - 1) / 2);
            assert.ok(
              Math.abs(arrow.u - u[n]) <= step && Math.abs(arrow.v - v[n]) <= step,
              `arrow ${n}`,
            );
          }
          await page.close();
          // the vertical wind on its own: signed, so diverging about 0
          const second = await open(
            `${path.basename(VARIANTS)}/palm`,
            query.replace('theta', 'updraft'),
          );
          await second.page.waitForFunction(() => window.canyonViewer.sectionMap.current !== null);
          const updraft = await second.page.evaluate(() => window.canyonViewer.sectionMap.current);
          assert.equal(updraft.map, 'RdBu_r');
          assert.equal(updraft.range[0], -updraft.range[1]);
          const w = robustRange(expected('w'));
          assert.ok(w[0] < 0 && w[1] > 0, `the file's w at 4 m spans ${w}`);
          const largest = Math.max(-w[0], w[1]);
          assert.ok(
            Math.abs(updraft.range[1] - largest) <=
              2 * quantisationError(converted.variables.updraft.range),
            `${updraft.range} against ±${largest}`,
          );
          assert.deepEqual([...errors, ...second.errors], []);
          await second.page.close();
        },
      );

      await t.test('golden images: the sections in the scene, and the map', async () => {
        fs.mkdirSync(output, { recursive: true });
        // the volume clear and the wind off, so that the sections are what is seen
        const { page, errors } = await open(
          'sample',
          'section=2&vsection=y:400&opacity=0&hide=wind',
        );
        await page.waitForFunction(() => window.canyonViewer.section.vertical !== null);
        await texturesIn(page);
        // each image compared, so that a mismatch of the first still leaves the second's files
        const failures = [];
        for (const [name, id] of [
          ['sample-sections', 'view'],
          ['section-map', 'section-map-box'],
        ]) {
          const clip = await page.evaluate((element) => {
            const { x, y, width, height } = document
              .getElementById(element)
              .getBoundingClientRect();
            return {
              x: Math.round(x),
              y: Math.round(y),
              width: Math.round(width),
              height: Math.round(height),
            };
          }, id);
          const file = path.join(output, `${name}.png`);
          await page.screenshot({ path: file, clip });
          try {
            assertGolden(name, PNG.sync.read(fs.readFileSync(file)), version);
          } catch (error) {
            failures.push(error.message);
          }
        }
        assert.deepEqual(failures, []);
        assert.deepEqual(errors, []);
        await page.close();
      });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
