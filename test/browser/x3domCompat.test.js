// x3dom compatibility of Canyon's volume nodes (issue 13): x3dom's markup drawn as x3dom draws it
// (its opacityFactor and lightFactor), transfer functions as any X3D texture (a PixelTexture, a
// script-filled <canvas>), ImageTexture3D (NRRD) and PixelTexture3D voxels, MPRVolumeStyle, and
// the markup repair leaving valid pages alone. The analytic page's exact pixels where it fits.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import test from 'node:test';
import { PNG } from 'pngjs';
import { browserSkip, launchBrowser, serve } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import assert from 'node:assert/strict';
import {
  ALPHA,
  ALPHA_BYTE,
  ANALYTIC_OUTPUT,
  TABLE,
  atlas,
  centrePixel,
  near,
} from '../helpers/analyticPage.js';
import { codesOfNrrd, readNrrd } from '../../src/shared/nrrd.js';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';

// x3dom 1.8.3's ray: 85 samples, each √2/85 of texture space; the analytic ray crosses 1 of it
const X3DOM_SAMPLES = 85 / Math.SQRT2;
const ALPHA_HEX = ALPHA_BYTE.toString(16).padStart(2, '0');

/** The centre pixel x3dom's formula gives a constant colour of table opacity `a` and `rgb`. */
function x3domPixel(rgb, a, { opacityFactor = 6, lightFactor = 1.2 } = {}) {
  const alpha = 1 - (1 - Math.min(1, (a * opacityFactor) / 85)) ** X3DOM_SAMPLES;
  return rgb.map((c) => Math.min(255, c * lightFactor * alpha));
}

// the centre of a ray through 8 voxels of opacity ALPHA, and through 4
const EIGHT = 255 * (1 - (1 - ALPHA) ** 8);
const FOUR = 255 * (1 - (1 - ALPHA) ** 4);

/** 8 × 8 × 8 values: f(i, j, k) for the 2 × 2 column the middle ray runs down, g elsewhere. */
function columnVolume(f, g) {
  const values = [];
  for (let k = 0; k < 8; k++)
    for (let j = 0; j < 8; j++)
      for (let i = 0; i < 8; i++) values.push(i >= 3 && i <= 4 && j >= 3 && j <= 4 ? f(k) : g(k));
  return values;
}

/** A file's bytes as an ArrayBuffer of their own. */
const fileBytes = (file) => new Uint8Array(fs.readFileSync(path.join(REPOSITORY, file))).buffer;

/** An NRRD file in the analytic output folder; returns its path on the test server. */
function nrrdFile(name, header, data) {
  const text = `NRRD0004\n# Canyon test volume\n${header.join('\n')}\n\n`;
  fs.mkdirSync(ANALYTIC_OUTPUT, { recursive: true });
  fs.writeFileSync(path.join(ANALYTIC_OUTPUT, name), Buffer.concat([Buffer.from(text), data]));
  return `/test/output/analytic/${name}`;
}

/** The x3domVoxels page's centre pixel, and what the page said. */
async function voxelsCentre(browser, origin, query) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error' && !/favicon/.test(message.text())) errors.push(message.text());
  });
  await page.setViewport({ width: 64, height: 64 });
  const parameters = new URLSearchParams({ table: JSON.stringify(TABLE), ...query });
  await page.goto(`${origin}/test/browser/pages/x3domVoxels.html?${parameters}`);
  await page.waitForFunction('window.drawn === true', { timeout: 60000 });
  const shot = PNG.sync.read(
    await page.screenshot({ clip: { x: 0, y: 0, width: 64, height: 64 } }),
  );
  await page.close();
  return {
    centre: Array.from(shot.data.subarray(4 * (32 * 64 + 32), 4 * (32 * 64 + 32) + 3)),
    errors,
  };
}

test('NRRD: headers, types, byte orders and encodings; values made codes 1..255', async () => {
  const ascii = nrrdFile(
    'ascii.nrrd',
    ['type: short', 'dimension: 3', 'sizes: 2 1 2', 'encoding: ascii', 'spacings: 0.5 1 2'],
    Buffer.from('-10 0\n30 nan'),
  );
  const nrrd = await readNrrd(fileBytes(ascii));
  assert.deepEqual(nrrd.sizes, [2, 1, 2]);
  assert.deepEqual(nrrd.spacings, [0.5, 1, 2]);
  assert.deepEqual(
    Array.from(codesOfNrrd(nrrd)),
    [1, 65, 255, 0],
    '-10 → 1, 30 → 255, NaN missing',
  );
  const big = Buffer.alloc(8);
  [1, 2, 3, 4].forEach((v, n) => big.writeUInt16BE(v, 2 * n));
  const file = nrrdFile(
    'big.nrrd',
    ['type: ushort', 'dimension: 4', 'sizes: 2 2 1 1', 'endian: big', 'encoding: gzip'],
    zlib.gzipSync(big),
  );
  const read = await readNrrd(fileBytes(file));
  assert.deepEqual(Array.from(read.values), [1, 3], 'the first component, big-endian, gunzipped');
  await assert.rejects(
    readNrrd(
      new TextEncoder().encode('NRRD0004\ntype: quad\ndimension: 3\nsizes: 1 1 1\n\n').buffer,
      'q.nrrd',
    ),
    /q\.nrrd has type "quad"/,
  );
});

test('x3dom compatibility', { skip: browserSkip }, async (t) => {
  const vite = await startVite();
  const browser = await launchBrowser();
  const red = atlas('constant-200', () => 200);
  const render = (query, action, options) =>
    centrePixel(browser, vite.origin, { atlas: red, ...query }, action, options);
  try {
    await t.test('opacityFactor and lightFactor in markup mean what x3dom means', async () => {
      const markup = (attributes) =>
        `<opacitymapvolumestyle id="style" ${attributes}></opacitymapvolumestyle>`;
      const { centre } = await render({ markup: markup('opacityFactor="6" lightFactor="1.2"') });
      near(centre, x3domPixel([255, 0, 0], ALPHA), 'x3dom 6 and 1.2');
      const only = await render({ markup: markup('opacityFactor="20"') });
      near(only.centre, x3domPixel([255, 0, 0], ALPHA, { opacityFactor: 20 }), 'x3dom 20, 1.2');
      // the script API keeps Canyon's meaning: half the opacity of each voxel, over x3dom's
      const scripted = await render(
        { markup: markup('opacityFactor="6" lightFactor="1"') },
        (page) =>
          page.evaluate(() => {
            document.getElementById('style')._x3domNode.setOpacityFactor(0.5);
            return new Promise((resolve) =>
              requestAnimationFrame(() => requestAnimationFrame(resolve)),
            );
          }),
      );
      near(scripted.centre, x3domPixel([255, 0, 0], ALPHA * 0.5, { lightFactor: 1 }), 'script');
    });

    await t.test('a PixelTexture is a transfer function', async () => {
      const { centre } = await render({
        markup: `<opacitymapvolumestyle id="pixels"><pixeltexture containerField="transferFunction" image="1 1 4 0x00FF00${ALPHA_HEX}"></pixeltexture></opacitymapvolumestyle>`,
      });
      near(centre, [0, 255 * (1 - (1 - ALPHA) ** 8), 0], 'green, the pixel');
    });

    await t.test(
      "x3dom's <Texture> holding a <canvas> is read, and read again when redrawn",
      async () => {
        const markup = `<opacitymapvolumestyle id="canvasStyle"><texture containerField="transferFunction"><canvas id="tf" width="4" height="1"></canvas></texture></opacitymapvolumestyle>`;
        const fill = (colour) => (page) =>
          page.evaluate(async (colour) => {
            const canvas = document.getElementById('tf');
            const context = canvas.getContext('2d');
            context.clearRect(0, 0, 4, 1);
            context.fillStyle = colour;
            context.fillRect(0, 0, 4, 1);
            document.getElementById('scene').runtime.canvas.doc.needRender = true;
            await new Promise((resolve) =>
              requestAnimationFrame(() => requestAnimationFrame(resolve)),
            );
          }, colour);
        const blank = await render({ markup });
        near(blank.centre, [0, 0, 0], 'a blank canvas draws nothing');
        const painted = await render({ markup }, fill(`rgba(255, 0, 255, ${ALPHA_BYTE / 255})`));
        const expected = 255 * (1 - (1 - ALPHA) ** 8);
        near(painted.centre, [expected, 0, expected], 'magenta, as painted after the first frame');
      },
    );

    await t.test('a texture that holds nothing readable is said, not ignored', async () => {
      const { errors } = await render(
        {
          markup: `<opacitymapvolumestyle id="empty"><texture DEF="nothing" containerField="transferFunction"></texture></opacitymapvolumestyle>`,
        },
        null,
        { expectErrors: true },
      );
      assert.ok(
        errors.some((error) =>
          /transfer function <Texture DEF="nothing"> holds nothing/.test(error),
        ),
        errors.join('\n'),
      );
    });

    await t.test('ImageTexture3D voxels from an NRRD: uint16 big-endian raw', async () => {
      const data = Buffer.alloc(512 * 2);
      columnVolume(
        () => 250,
        () => 1000,
      ).forEach((v, n) => data.writeUInt16BE(v, 2 * n));
      const nrrd = nrrdFile(
        'column.nrrd',
        [
          'type: uint16',
          'dimension: 3',
          'sizes: 8 8 8',
          'endian: big',
          'encoding: raw',
          'spacings: 1 1 1',
        ],
        data,
      );
      const { centre, errors } = await voxelsCentre(browser, vite.origin, { nrrd });
      assert.deepEqual(errors, []);
      // 250 is the lowest value, code 1 (blue); 1000 code 255 (red)
      near(centre, [0, 0, EIGHT], 'the column is blue through 8 voxels');
    });

    await t.test('ImageTexture3D voxels from an NRRD: gzip floats, NaN missing', async () => {
      const values = columnVolume(
        (k) => (k >= 4 ? NaN : 0.25),
        () => 1,
      );
      const floats = Buffer.from(Float32Array.from(values).buffer);
      const nrrd = nrrdFile(
        'column-float.nrrd.gz.nrrd',
        ['type: float', 'dimension: 3', 'sizes: 8 8 8', 'endian: little', 'encoding: gzip'],
        zlib.gzipSync(floats),
      );
      const { centre, errors } = await voxelsCentre(browser, vite.origin, { nrrd });
      assert.deepEqual(errors, []);
      near(centre, [0, 0, FOUR], 'four valid voxels of the column');
    });

    await t.test('PixelTexture3D voxels: components, width, height, depth, values', async () => {
      const values = columnVolume(
        () => 100,
        () => 200,
      );
      const { centre, errors } = await voxelsCentre(browser, vite.origin, {
        pixels: `1 8 8 8 ${values.join(' ')}`,
      });
      assert.deepEqual(errors, []);
      near(centre, [0, 0, EIGHT], 'code 100, blue');
      // two components: intensity and alpha; alpha 0 is missing
      const halves = columnVolume(
        (k) => (k >= 4 ? 0x6400 : 0x64ff),
        () => 0xc8ff,
      );
      const half = await voxelsCentre(browser, vite.origin, {
        pixels: `2 8 8 8 ${halves.join(' ')}`,
      });
      near(half.centre, [0, 0, FOUR], 'the half of alpha 0 is missing');
      const wrong = await voxelsCentre(browser, vite.origin, { pixels: '1 8 8 8 1 2 3' });
      assert.ok(
        wrong.errors.some((error) =>
          /the PixelTexture3D's image \(1 components, 8×8×8: 512 values after the first four, 3 given\) has 12 bytes/.test(
            error,
          ),
        ),
        wrong.errors.join('\n'),
      );
    });

    await t.test(
      'MPRVolumeStyle shows the voxel on its plane, hidden behind a building',
      async () => {
        // codes rise with the slice: 40 + 20 k; the ray runs down z from texture z = 1
        const slices = atlas('slices-rising', (i, j, k) => 40 + 20 * k);
        const mpr = (plane, style = '', inside = '') =>
          `<mprvolumestyle id="mpr" ${style}>${inside}<mprplane normal="0 0 1" position="${plane}"></mprplane></mprvolumestyle>`;
        // texture z 0.75 lies between slices 5 and 6 (centres 5.5 / 8): code 150, grey
        const front = await render({ atlas: slices, markup: mpr(0.75) });
        near(front.centre, [150, 150, 150], 'the grey of code 150 on the plane');
        near(front.corner, [0, 0, 0], 'beside the box nothing');
        // the slab's top is at the middle: a plane under it is hidden, one above shows over it
        const hidden = await render({ atlas: slices, markup: mpr(0.25), box: '1' });
        near(hidden.centre, [0, 255, 0], 'the building in front of the plane');
        const over = await render({ atlas: slices, markup: mpr(0.75), box: '1' });
        near(over.centre, [150, 150, 150], 'the plane in front of the building');
        // through a transfer function, opaque (forceOpaque, the default) or not
        const green =
          '<pixeltexture containerField="transferFunction" image="1 1 4 0x00FF0080"></pixeltexture>';
        const opaque = await render({ atlas: slices, markup: mpr(0.75, '', green) });
        near(opaque.centre, [0, 255, 0], "the function's colour, opaque");
        const clear = await render({
          atlas: slices,
          markup: mpr(0.75, 'forceOpaque="false"', green),
        });
        near(clear.centre, [0, 128, 0], "the function's colour at its opacity");
      },
    );

    await t.test('a hand-written ComposedShader volume renders as under x3dom alone', async () => {
      // a ball: codes falling from the middle outward
      const ball = atlas('ball', (i, j, k) =>
        Math.max(0, Math.round(255 * (1 - Math.hypot(i - 3.5, j - 3.5, k - 3.5) / 4))),
      );
      const shots = {};
      for (const plain of [false, true]) {
        const page = await browser.newPage();
        const errors = [];
        page.on('pageerror', (error) => errors.push(error.message));
        page.on('console', (message) => {
          if (message.type() === 'error' && !/favicon|404/.test(message.text()))
            errors.push(message.text());
        });
        // x3dom alone: Canyon's module answered empty
        await page.setRequestInterception(true);
        page.on('request', (request) =>
          plain && request.url().includes('/src/canyon.js')
            ? request.respond({ status: 200, contentType: 'text/javascript', body: '' })
            : request.continue(),
        );
        await page.setViewport({ width: 128, height: 128 });
        await page.goto(
          `${vite.origin}/test/browser/pages/x3domComposedShader.html?atlas=${encodeURIComponent(ball)}`,
        );
        // drawn once the atlas has loaded: the middle is bright
        let shot;
        for (let tries = 0; tries < 100; tries++) {
          const clip = { x: 0, y: 0, width: 128, height: 128 };
          shot = PNG.sync.read(await page.screenshot({ clip }));
          if (shot.data[4 * (64 * 128 + 64)] > 100) break;
          await new Promise((resolve) => setTimeout(resolve, 200));
        }
        shots[plain ? 'x3dom' : 'canyon'] = shot;
        await page.close();
        assert.deepEqual(errors, [], plain ? 'x3dom alone' : 'with Canyon');
      }
      fs.mkdirSync(ANALYTIC_OUTPUT, { recursive: true });
      fs.writeFileSync(
        path.join(ANALYTIC_OUTPUT, 'composed-shader.png'),
        PNG.sync.write(shots.canyon),
      );
      let differing = 0;
      for (let n = 0; n < shots.canyon.data.length; n += 4)
        if (Math.abs(shots.canyon.data[n] - shots.x3dom.data[n]) > 2) differing++;
      // the atlas's TextureProperties (NEAREST) stay with it: the ball's voxels show as blocks
      assert.equal(differing, 0, `${differing} pixels differ from x3dom's own render`);
    });

    const teapot = sharedData('atlas/lebarba_teapot.raw.png');
    await t.test(
      "x3dom's opacity-map page shape: factors 6 and 1.2, a canvas function, a red teapot",
      { skip: teapot.skip },
      async () => {
        const data = await serve({ '/': path.dirname(teapot.file) });
        const page = await browser.newPage();
        const errors = [];
        page.on('pageerror', (error) => errors.push(error.message));
        await page.setViewport({ width: 400, height: 400 });
        const atlasUrl = `${data.origin}/${path.basename(teapot.file)}`;
        await page
          .goto(
            `${vite.origin}/test/browser/pages/x3domOpacity.html?atlas=${encodeURIComponent(atlasUrl)}`,
          )
          .then(() => page.waitForFunction('window.drawn === true', { timeout: 90000 }))
          .finally(() => data.close());
        const clip = { x: 0, y: 0, width: 400, height: 400 };
        const png = PNG.sync.read(await page.screenshot({ clip }));
        fs.writeFileSync(path.join(ANALYTIC_OUTPUT, 'x3dom-opacity.png'), PNG.sync.write(png));
        await page.close();
        assert.deepEqual(errors, []);
        let red = 0;
        let grey = 0;
        let brightest = 0;
        for (let n = 0; n < png.data.length; n += 4) {
          const [r, g, b] = png.data.subarray(n, n + 3);
          if (r > 20 && r > 2 * Math.max(g, b)) red++;
          else if (Math.min(r, g, b) > 20) grey++;
          brightest = Math.max(brightest, r);
        }
        // the canvas's red: the teapot shows, and no grey slab as the ramp would draw
        assert.ok(red > 500, `${red} red pixels`);
        assert.equal(grey, 0, `${grey} grey pixels`);
        // translucent, as x3dom's 6/85 a sample makes it (Canyon's meaning of 6, six times each
        // voxel's opacity, saturates the shell)
        assert.ok(brightest < 150, `the brightest red is ${brightest}`);
      },
    );
  } finally {
    await browser.close();
    await vite.close();
  }
});
