// The sections of the sample district in headless Chromium: a press on a plane in the 3D view and
// a drag move it to the metres under the pointer (the camera staying put), on the grid as it is
// and turned on the map; the 2D map beside the view has the data's colours at known cells,
// isolines, the buildings' footprints, the probe ringed and a readout in units; and golden images
// of the sections in the scene and of the map (test/golden, budget in test/golden/budget.json).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { REPOSITORY } from '../helpers/sharedData.js';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { assertGolden } from '../helpers/golden.js';
import { makeSample } from '../../tools/sample.js';
import { unpackAtlas } from '../../src/shared/atlasLayout.js';
import { decodeValue } from '../../src/shared/valueEncoding.js';
import { viridis } from '../../src/shared/colorMap.js';
import { fromGridFrame } from '../../src/shared/gridRotation.js';
import { geographicToWorld } from '../../src/shared/viewpoint.js';

const SAMPLE = path.join(REPOSITORY, 'public/datasets/sample');
const TURNED = path.join(REPOSITORY, `public/datasets/.sections-${process.pid}`);
const output = path.join(REPOSITORY, 'test/output');

/** The sample again, its grid turned 30° on the map (its files linked, dataset.json edited). */
function turnedSample() {
  fs.mkdirSync(TURNED, { recursive: true });
  process.on('exit', () => fs.rmSync(TURNED, { recursive: true, force: true }));
  for (const name of fs.readdirSync(SAMPLE))
    if (name !== 'dataset.json') fs.symlinkSync(path.join(SAMPLE, name), path.join(TURNED, name));
  const dataset = JSON.parse(fs.readFileSync(path.join(SAMPLE, 'dataset.json'), 'utf8'));
  dataset.grid.rotation = 30;
  fs.writeFileSync(path.join(TURNED, 'dataset.json'), JSON.stringify(dataset));
  return dataset;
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

/** The sample's frame 0 as values (NaN missing), from its atlas PNG as the viewer reads it. */
function sampleValues(dataset) {
  const entry = dataset.variables.temperature;
  const png = PNG.sync.read(fs.readFileSync(path.join(SAMPLE, entry.frames[0])));
  const codes = unpackAtlas(png.data, dataset.atlas, 4, 1);
  const [nx, ny] = dataset.grid.dimensions;
  return (i, j, k) => {
    const code = codes[i + nx * (j + ny * k)];
    return code === 0 ? NaN : decodeValue(code, entry.range);
  };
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
  { skip: browserSkip, timeout: 300000 },
  async (t) => {
    if (!fs.existsSync(path.join(SAMPLE, 'dataset.json'))) await makeSample({ quiet: true });
    const dataset = JSON.parse(fs.readFileSync(path.join(SAMPLE, 'dataset.json'), 'utf8'));
    turnedSample();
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
        [path.basename(TURNED), 30],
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
        'the map: the data’s colours, isolines, footprints, probe and readout',
        async () => {
          const value = sampleValues(dataset);
          const [nx, ny] = dataset.grid.dimensions;
          const opaque = `tf=${'ffffffff'.repeat(18)}&opacity=1`;
          const { page, errors } = await open('sample', `section=2&hide=wind&${opaque}`);
          await page.waitForFunction(() => window.canyonViewer.sectionMap.current !== null);
          // a street cell and a building's (missing at 2 m)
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
          const { range } = dataset.variables.temperature;
          const expected = [
            ...viridis((value(...street, 0) - range[0]) / (range[1] - range[0])),
            255,
          ];
          map.pixels[0].forEach((channel, c) =>
            assert.ok(Math.abs(channel - expected[c]) <= 3, `${map.pixels[0]} vs ${expected}`),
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
          // another frame: the map follows
          await page.evaluate(() => window.canyonViewer.time.seek(3));
          await page.waitForFunction(() => window.canyonViewer.sectionMap.frame === 3);
          assert.deepEqual(errors, []);
          await page.close();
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
          assertGolden(name, PNG.sync.read(fs.readFileSync(file)), version);
        }
        assert.deepEqual(errors, []);
        await page.close();
      });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
