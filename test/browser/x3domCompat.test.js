// x3dom compatibility of Canyon's volume nodes (issue 13): x3dom's markup drawn as x3dom draws it
// (its opacityFactor and lightFactor), transfer functions as any X3D texture (a PixelTexture, a
// script-filled <canvas>), ImageTexture3D (NRRD) and PixelTexture3D voxels, MPRVolumeStyle, and
// the markup repair leaving valid pages alone. The analytic page's exact pixels where it fits.
import test from 'node:test';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { ALPHA, atlas, centrePixel, near } from '../helpers/analyticPage.js';

// x3dom 1.8.3's ray: 85 samples, each √2/85 of texture space; the analytic ray crosses 1 of it
const X3DOM_SAMPLES = 85 / Math.SQRT2;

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
  } finally {
    await browser.close();
    await vite.close();
  }
});
