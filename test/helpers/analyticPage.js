// The analytic render page (test/browser/pages/analytic.html) as the render tests drive it: an
// orthographic camera looking down at a 2 × 2 × 2 box of 8 × 8 × 8 voxels, atlases made from a
// function of the voxel, and the pixels of the centre, a corner and an edge read back.
import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import { REPOSITORY } from './sharedData.js';
import { writePng } from '../../tools/io/pngFile.js';
import { atlasLayout, packAtlas } from '../../src/shared/atlasLayout.js';

export const ANALYTIC_OUTPUT = path.join(REPOSITORY, 'test/output/analytic');
const output = ANALYTIC_OUTPUT;
export const ALPHA_BYTE = 26;
export const ALPHA = ALPHA_BYTE / 255;
const TOLERANCE = 2;

/** codes < 150 blue, codes >= 150 red, both with opacity ALPHA per voxel; code 0 never shows */
export const TABLE = Array.from({ length: 256 }, (_, code) =>
  code < 150 ? [0, 0, 255, ALPHA_BYTE] : [255, 0, 0, ALPHA_BYTE],
).flat();

/** The page's 8 × 8 × 8 voxels as an atlas of 4 × 2 tiles (32 × 16 pixels). */
export const ANALYTIC_LAYOUT = {
  ...atlasLayout([8, 8, 8]),
  slicesOverX: 4,
  slicesOverY: 2,
  width: 32,
  height: 16,
};

/** An 8 × 8 × 8 atlas (4 × 2 tiles) with codes from f(i, j, k). */
export function atlas(name, f) {
  return atlasOf(name, [8, 8, 8], [4, 2], f, { layoutText: false });
}

/**
 * An atlas of `dimensions` voxels in `tiles` (across, down) with codes from f(i, j, k), and its
 * URL on the page's server; its layout is written into the PNG unless not `layoutText`.
 */
export function atlasOf(name, dimensions, [across, down], f, { layoutText = true } = {}) {
  const [nx, ny, nz] = dimensions;
  const codes = new Uint8Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) codes[i + nx * (j + ny * k)] = f(i, j, k);
  const layout = {
    ...atlasLayout(dimensions),
    slicesOverX: across,
    slicesOverY: down,
    width: across * nx,
    height: down * ny,
  };
  fs.mkdirSync(output, { recursive: true });
  const text = layoutText ? { 'canyon:atlas': JSON.stringify(layout) } : {};
  writePng(
    path.join(output, `${name}.png`),
    packAtlas(codes, layout),
    layout.width,
    layout.height,
    1,
    text,
  );
  return `/test/output/analytic/${name}.png`;
}

/**
 * The render of the analytic page; `action(page)` runs once it has drawn, before the shot. Console
 * errors fail it unless `expectErrors`, when they are returned.
 */
export async function centrePixel(
  browser,
  origin,
  query,
  action = null,
  { expectErrors = false } = {},
) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  // console errors, but for the favicon that no test page has
  page.on('console', (message) => {
    if (message.type() === 'error' && !/favicon|404 \(Not Found\)/.test(message.text()))
      errors.push(message.text());
  });
  page.on('response', (response) => {
    if (response.status() >= 400 && !response.url().endsWith('/favicon.ico'))
      errors.push(`${response.status()} ${response.url()}`);
  });
  await page.setViewport({ width: 64, height: 64 });
  const parameters = new URLSearchParams({ table: JSON.stringify(TABLE), ...query });
  await page.goto(`${origin}/test/browser/pages/analytic.html?${parameters}`);
  await page.waitForFunction('window.drawn === true', { timeout: 60000 });
  await page.evaluate(
    () =>
      new Promise((resolve) =>
        globalThis.requestAnimationFrame(() => globalThis.requestAnimationFrame(resolve)),
      ),
  );
  if (action) await action(page);
  const shot = PNG.sync.read(
    await page.screenshot({ clip: { x: 0, y: 0, width: 64, height: 64 } }),
  );
  await page.close();
  // pages expected to complain return what they said instead
  if (!expectErrors) assert.deepEqual(errors, []);
  const at = (x, y) => Array.from(shot.data.subarray(4 * (y * 64 + x), 4 * (y * 64 + x) + 3));
  // the box spans pixels 11 to 53; the slab 21 to 43
  return { centre: at(32, 32), corner: at(2, 2), edge: at(32, 15), pixel: at, errors };
}

export const near = (actual, expected, label) =>
  expected.forEach((value, n) =>
    assert.ok(
      Math.abs(actual[n] - value) <= TOLERANCE,
      `${label}: got ${actual}, expected ${expected.map((v) => v.toFixed(1))}`,
    ),
  );
