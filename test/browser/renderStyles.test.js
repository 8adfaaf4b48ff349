// Analytic render tests of the composable render styles (BlendedVolumeStyle, ComposedVolumeStyle,
// `enabled`) and of what is not drawn being said: the analytic page's 8-voxel path, exact
// expected colours worked out here step by step as the ray caster composites them.
import test from 'node:test';
import assert from 'node:assert/strict';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import {
  ALPHA,
  ALPHA_BYTE,
  TABLE,
  atlas,
  atlasOf,
  centrePixel,
  near,
} from '../helpers/analyticPage.js';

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

    await t.test('a MIP coloured through an opacity map inside it (Canyon extension)', async () => {
      // codes 50 + 20 k: the maximum, 190, is red in the table, shown opaque
      const ramp = atlas('ramp-z', (i, j, k) => 50 + 20 * k);
      const { centre } = await centrePixel(browser, vite.origin, {
        atlas: ramp,
        markup:
          '<projectionvolumestyle type="MAX"><opacitymapvolumestyle id="inside" containerField="renderStyle"></opacitymapvolumestyle></projectionvolumestyle>',
        tables: JSON.stringify({ inside: TABLE }),
      });
      near(centre, [255, 0, 0], 'the maximum in the colour of the table');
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

test('isosurfaces and segments', { skip: browserSkip }, async (t) => {
  const vite = await startVite();
  const browser = await launchBrowser();
  // codes 120 + 80 z over the box's z from −1 to 1: the surface of code c is the plane
  // z = (c − 120) / 80
  const upward = atlas('ramp-z', (i, j, k) => 50 + 20 * k);
  // codes 200 − 160 r, r the distance from the box's centre (32 voxels over 2 units)
  const sphere = atlasOf('sphere', [32, 32, 32], [8, 4], (i, j, k) => {
    const r = Math.hypot(i + 0.5 - 16, j + 0.5 - 16, k + 0.5 - 16) / 16;
    return Math.max(1, Math.round(200 - 160 * r));
  });
  const lit = '<shadedvolumestyle lighting="true"></shadedvolumestyle>';
  const iso = (volume, values, query = {}, markup = lit) =>
    centrePixel(browser, vite.origin, {
      atlas: volume,
      node: 'isosurfacevolumedata',
      attributes: JSON.stringify({ surfaceValues: values }),
      markup,
      light: '0,0,-1',
      ...query,
    });
  try {
    await t.test(
      'an isosurface lies at the depth of its value: before or behind the box',
      async () => {
        // code 140: the plane z = 0.25, over the box's top (z = 0); code 100: z = −0.25, under it
        near((await iso(upward, String(140 / 255), { box: '1' })).centre, [255, 255, 255], 'over');
        near((await iso(upward, String(100 / 255), { box: '1' })).centre, [0, 255, 0], 'hidden');
        near((await iso(upward, String(100 / 255))).centre, [255, 255, 255], 'without the box');
      },
    );

    await t.test(
      'an isosurface of a sphere field: its radius, and its normals lit by n·L',
      async () => {
        // the surface of code 120 is the sphere r = 0.5; 64 px over 3 units; lit from the eye
        const material =
          '<shadedvolumestyle lighting="true"><material diffuseColor="1 1 1" ambientIntensity="0"></material></shadedvolumestyle>';
        const layout = { slices: '32', across: '8', down: '4' };
        const { pixel } = await iso(sphere, String(120 / 255), layout, material);
        for (const dx of [0, 6, 9, 12]) {
          const d = (dx + 0.5) / (64 / 3);
          const expected = d < 0.5 ? 255 * Math.sqrt(1 - (d / 0.5) ** 2) : 0;
          const [r] = pixel(32 + dx, 32);
          assert.ok(
            Math.abs(r - expected) <= 14,
            `${dx} px out: got ${r}, expected ${expected.toFixed(0)}`,
          );
        }
      },
    );

    await t.test('a segment switched off draws nothing; each segment has its style', async () => {
      const blue = Array.from({ length: 256 }, () => [0, 0, 255, ALPHA_BYTE]).flat();
      const segments = atlas('segments', (i) => (i < 4 ? 0 : 1));
      const render = (enabled) =>
        centrePixel(browser, vite.origin, {
          atlas: atlas('constant-200', () => 200),
          node: 'segmentedvolumedata',
          attributes: JSON.stringify({ segmentEnabled: enabled }),
          markup: `<imagetextureatlas containerField="segmentIdentifiers" url="${segments}" numberOfSlices="8" slicesOverX="4" slicesOverY="2"></imagetextureatlas><opacitymapvolumestyle id="seg0"></opacitymapvolumestyle><opacitymapvolumestyle id="seg1"></opacitymapvolumestyle>`,
          tables: JSON.stringify({ seg0: TABLE, seg1: blue }),
        });
      const X = 255 * (1 - (1 - ALPHA) ** 8);
      const both = await render('true true');
      near(both.pixel(24, 32), [X, 0, 0], 'segment 0: its red');
      near(both.pixel(40, 32), [0, 0, X], 'segment 1: its blue');
      const off = await render('true false');
      near(off.pixel(24, 32), [X, 0, 0], 'segment 0 still');
      near(off.pixel(40, 32), [0, 0, 0], 'segment 1 switched off');
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});

test('ray-start jitter', { skip: browserSkip }, async (t) => {
  const vite = await startVite();
  const browser = await launchBrowser();
  try {
    await t.test('a constant volume is exact with jitter: the path still adds up', async () => {
      const constant = atlas('constant-200', () => 200);
      for (const sd of ['0.5', '0.3', '2']) {
        const { pixel } = await centrePixel(browser, vite.origin, {
          atlas: constant,
          sd,
          jitter: '1',
        });
        for (const x of [30, 31, 32, 33])
          near(pixel(x, 32), [255 * (1 - (1 - ALPHA) ** 8), 0, 0], `sample distance ${sd}, x ${x}`);
      }
    });

    await t.test('neighbouring rays sample a layered volume at different depths', async () => {
      // a thin bright layer between steps: without jitter every ray misses it alike
      const layered = atlas('thin-layer', (i, j, k) => (k === 4 ? 255 : 60));
      const spread = async (jitter) => {
        const { pixel } = await centrePixel(browser, vite.origin, {
          atlas: layered,
          sd: '2',
          markup: '<projectionvolumestyle type="MAX"></projectionvolumestyle>',
          jitter,
        });
        const values = [28, 29, 30, 31, 32, 33, 34, 35].map((x) => pixel(x, 32)[0]);
        return Math.max(...values) - Math.min(...values);
      };
      assert.equal(await spread('0'), 0, 'without jitter: the same in every ray');
      assert.ok((await spread('1')) > 20, 'with jitter: rays differ');
    });
  } finally {
    await browser.close();
    await vite.close();
  }
});

test('empty-space skipping changes no pixel', { skip: browserSkip }, async () => {
  const vite = await startVite();
  const browser = await launchBrowser();
  try {
    // a ball of code 200 in air of code 50, which the table leaves clear: whole blocks of 8³
    // voxels are stepped over
    const ball = atlasOf('ball', [32, 32, 32], [8, 4], (i, j, k) =>
      Math.hypot(i - 15.5, j - 15.5, k - 15.5) < 9 ? 200 : 50,
    );
    const table = Array.from({ length: 256 }, (_, code) =>
      code < 100 ? [0, 0, 0, 0] : [255, 128, 0, ALPHA_BYTE],
    ).flat();
    const render = (noSkip) =>
      centrePixel(browser, vite.origin, {
        atlas: ball,
        slices: '32',
        across: '8',
        down: '4',
        table: JSON.stringify(table),
        ...(noSkip ? { 'canyon-no-skip': '1' } : {}),
      });
    const [skipped, every] = [await render(false), await render(true)];
    for (const [x, y] of [
      [32, 32],
      [26, 30],
      [38, 35],
      [20, 32],
      [44, 44],
    ])
      assert.deepEqual(skipped.pixel(x, y), every.pixel(x, y), `pixel ${x}, ${y}`);
    assert.ok(skipped.centre[0] > 100, `the ball shows: ${skipped.centre}`);
  } finally {
    await browser.close();
    await vite.close();
  }
});
