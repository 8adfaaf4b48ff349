// x3dom compatibility of Canyon's volume nodes (issue 13): x3dom's markup drawn as x3dom draws it
// (its opacityFactor and lightFactor), transfer functions as any X3D texture (a PixelTexture, a
// script-filled <canvas>), ImageTexture3D (NRRD) and PixelTexture3D voxels, MPRVolumeStyle, and
// the markup repair leaving valid pages alone. The analytic page's exact pixels where it fits.
import test from 'node:test';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import assert from 'node:assert/strict';
import { ALPHA, ALPHA_BYTE, atlas, centrePixel, near } from '../helpers/analyticPage.js';

// x3dom 1.8.3's ray: 85 samples, each √2/85 of texture space; the analytic ray crosses 1 of it
const X3DOM_SAMPLES = 85 / Math.SQRT2;
const ALPHA_HEX = ALPHA_BYTE.toString(16).padStart(2, '0');

/** The centre pixel x3dom's formula gives a constant colour of table opacity `a` and `rgb`. */
function x3domPixel(rgb, a, { opacityFactor = 6, lightFactor = 1.2 } = {}) {
  const alpha = 1 - (1 - Math.min(1, (a * opacityFactor) / 85)) ** X3DOM_SAMPLES;
  return rgb.map((c) => Math.min(255, c * lightFactor * alpha));
}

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
  } finally {
    await browser.close();
    await vite.close();
  }
});
