// Analytic render tests of the composable render styles (BlendedVolumeStyle, ComposedVolumeStyle,
// `enabled`) and of what is not drawn being said: the analytic page's 8-voxel path, exact
// expected colours worked out here step by step as the ray caster composites them.
import test from 'node:test';
import assert from 'node:assert/strict';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { ALPHA, TABLE, atlas, centrePixel, near } from '../helpers/analyticPage.js';

// the analytic page's sample distance: 0.5 voxels, 16 whole steps over 8 voxels
const STEP = 0.5;
const stepAlpha = (alpha) => 1 - (1 - alpha) ** STEP;

/** Front-to-back compositing of `steps` equal premultiplied samples, as bytes. */
function composite(sample, steps) {
  const total = [0, 0, 0, 0];
  for (let n = 0; n < steps; n++) {
    const left = 1 - total[3];
    for (let c = 0; c < 4; c++) total[c] += left * sample[c];
  }
  return total.slice(0, 3).map((value) => 255 * value);
}

/** A blended style over the page's opacity map: the second volume classified by the same table. */
function blended(url, weights, { enabled = true } = {}) {
  const [first, second] = weights;
  return `<blendedvolumestyle id="blend" enabled="${enabled}" weightFunction1="${first[0]}" weightConstant1="${first[1] ?? 0.5}" weightFunction2="${second[0]}" weightConstant2="${second[1] ?? 0.5}"><imagetextureatlas containerField="voxels" url="${url}" numberOfSlices="8" slicesOverX="4" slicesOverY="2"></imagetextureatlas><opacitymapvolumestyle id="style-b" containerField="renderStyle"></opacitymapvolumestyle></blendedvolumestyle>`;
}

const composed = (...styles) =>
  `<composedvolumestyle id="composed"><opacitymapvolumestyle id="style"></opacitymapvolumestyle>${styles.join('')}</composedvolumestyle>`;

test('composable render styles', { skip: browserSkip }, async (t) => {
  const vite = await startVite();
  const browser = await launchBrowser();
  // the page's volume is red (code 200), the blended one blue (code 100), both of opacity ALPHA
  const red = atlas('constant-200', () => 200);
  const blue = atlas('constant-100', () => 100);
  const a = stepAlpha(ALPHA);
  const render = (markup, query = {}) =>
    centrePixel(browser, vite.origin, {
      atlas: red,
      markup,
      tables: JSON.stringify({ 'style-b': TABLE }),
      ...query,
    });
  try {
    await t.test('blend weights: constants 0 and 1 show the second volume alone', async () => {
      const { centre } = await render(
        composed(
          blended(blue, [
            ['CONSTANT', 0],
            ['CONSTANT', 1],
          ]),
        ),
      );
      near(centre, composite([0, 0, a, a], 16), 'second only');
    });

    await t.test('blend weights: 0.5 and 0.5 (the standard default) average the two', async () => {
      const { centre } = await render(composed(blended(blue, [['CONSTANT'], ['CONSTANT']])));
      near(centre, composite([a / 2, 0, a / 2, a], 16), 'average');
    });

    await t.test('ONE_MINUS_ALPHA1 and 1 put the second volume over the first', async () => {
      const { centre } = await render(
        composed(blended(blue, [['ONE_MINUS_ALPHA1'], ['CONSTANT', 1]])),
      );
      near(centre, composite([a * (1 - a), 0, a, a * (2 - a)], 16), 'blue over red');
    });

    await t.test('a blend stops at the box in the middle: what lies behind is hidden', async () => {
      const { centre } = await render(
        composed(blended(blue, [['ONE_MINUS_ALPHA1'], ['CONSTANT', 1]])),
        { box: '1' },
      );
      // the slab's top is at the middle: 8 steps of the blend, then its green
      const front = composite([a * (1 - a), 0, a, a * (2 - a)], 8);
      const left = (1 - a * (2 - a)) ** 8;
      near(centre, [front[0], 255 * left, front[2]], 'front half, then green');
    });

    await t.test('a BlendedVolumeStyle alone blends with the X3D ramp of the first', async () => {
      const { centre } = await render(
        blended(blue, [
          ['CONSTANT', 0],
          ['CONSTANT', 1],
        ]),
      );
      near(centre, composite([0, 0, a, a], 16), 'second only');
    });

    await t.test('a style switched off (enabled="false") is left out', async () => {
      const { centre } = await render(
        composed(
          blended(
            blue,
            [
              ['CONSTANT', 0],
              ['CONSTANT', 1],
            ],
            { enabled: false },
          ),
        ),
      );
      near(centre, composite([a, 0, 0, a], 16), 'the first alone');
    });

    await t.test('an unknown style is named and the default is drawn', async () => {
      const { centre, errors } = await centrePixel(
        browser,
        vite.origin,
        { atlas: red, markup: '<cartoonishvolumestyle></cartoonishvolumestyle>' },
        // the message out of the way of the pixel under it
        (page) =>
          page.evaluate(() => {
            document.querySelector('.canyon-errors').style.display = 'none';
          }),
        { expectErrors: true },
      );
      assert.ok(
        errors.some((text) => text.includes('<cartoonishvolumestyle>')),
        `the message names it: ${errors.join(' | ')}`,
      );
      // the X3D default: code 200 as grey and opacity per voxel
      const grey = 200 / 255;
      const g = 1 - (1 - grey) ** STEP;
      near(centre, composite([g * grey, g * grey, g * grey, g], 16), 'the ramp');
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});

test('gradient render styles', { skip: browserSkip }, async (t) => {
  const vite = await startVite();
  const browser = await launchBrowser();
  // codes rising toward the camera (z) or across the view (x): the surface faces the eye, or is
  // seen edge-on; through the centre the codes are below 150 in x (blue) and cross it in z
  const upward = atlas('ramp-z', (i, j, k) => 50 + 20 * k);
  const across = atlas('ramp-x', (i) => 50 + 20 * i);
  const X = 255 * (1 - (1 - ALPHA) ** 8);
  const render = (volume, style, query = {}) =>
    centrePixel(browser, vite.origin, { atlas: volume, markup: composed(style), ...query });
  try {
    await t.test(
      'shading turns with the light: n·L of the light from above and at 60°',
      async () => {
        const shaded =
          '<shadedvolumestyle lighting="true"><material diffuseColor="1 0 0" ambientIntensity="0"></material></shadedvolumestyle>';
        const above = await render(upward, shaded, { light: '0,0,-1' });
        near(above.centre, [X, 0, 0], 'lit from above');
        const s = Math.sin(Math.PI / 3).toFixed(6);
        const slanted = await render(upward, shaded, { light: `${s},0,-0.5` });
        near(slanted.centre, [X / 2, 0, 0], 'lit at 60°: half');
        const side = await render(upward, shaded, { light: '1,0,0' });
        near(side.centre, [0, 0, 0], 'lit from the side: dark');
        const boxed = await render(upward, shaded, { light: '0,0,-1', box: '1' });
        const front = 255 * (1 - (1 - ALPHA) ** 4);
        near(boxed.centre, [front, 255 * (1 - ALPHA) ** 4, 0], 'front half, then the box');
      },
    );

    await t.test('tone mapping goes from cool to warm with n·L', async () => {
      const tone = '<tonemappedvolumestyle></tonemappedvolumestyle>';
      near((await render(upward, tone, { light: '0,0,-1' })).centre, [X, X, 0], 'facing: warm');
      near(
        (await render(upward, tone, { light: '1,0,0' })).centre,
        [X / 2, X / 2, X / 2],
        'edge-on to the light: half way',
      );
    });

    await t.test('edges seen edge-on take the edge colour; faces keep theirs', async () => {
      const edge = '<edgeenhancementvolumestyle edgeColor="0 1 0 1"></edgeenhancementvolumestyle>';
      near((await render(across, edge)).centre, [0, X, 0], 'edge-on: the edge colour');
      const faced = await render(upward, edge);
      const plain = await render(upward, '');
      near(faced.centre, plain.centre, 'facing the eye: unchanged');
    });

    await t.test(
      'silhouettes: opacity (1 − |n·V|) with the standard default sharpness',
      async () => {
        const silhouette =
          '<silhouetteenhancementvolumestyle silhouetteRetainedOpacity="0" silhouetteBoundaryOpacity="1" silhouetteSharpness="1"></silhouetteenhancementvolumestyle>';
        near((await render(upward, silhouette)).centre, [0, 0, 0], 'face-on: clear');
        near((await render(across, silhouette)).centre, [0, 0, X], 'edge-on: kept');
      },
    );

    await t.test('boundaries: opacity × (retained + boundary · |∇f|^factor)', async () => {
      const boundary = '<boundaryenhancementvolumestyle></boundaryenhancementvolumestyle>';
      const kept = 0.2 + 0.9 * (20 / 255) ** 2;
      const alpha = 1 - (1 - (1 - (1 - ALPHA) ** STEP) * kept) ** 16;
      near((await render(across, boundary)).centre, [0, 0, 255 * alpha], 'the gradient of a ramp');
    });

    await t.test('cartoon bands: parallel colour face-on, orthogonal edge-on', async () => {
      const cartoon = '<cartoonvolumestyle parallelColor="1 0 0 1"></cartoonvolumestyle>';
      near((await render(upward, cartoon)).centre, [X, 0, 0], 'face-on');
      near((await render(across, cartoon)).centre, [X, X, X], 'edge-on');
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});
