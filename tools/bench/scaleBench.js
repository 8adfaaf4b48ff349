// Scale benchmark (issue 12): datasets of 250×250×25, 1000×1000×200 and 2048×2048×512 made
// procedurally (scaleField.js: a street canyon, building blocks as missing cubes, a moving plume)
// and written as Canyon stores with the converter's pyramid writer, the field computed a run of
// bricks at a time so no grid is ever held whole (scaleStore.js, in a child process of its own
// for its peak RSS: scaleChild.js). Then each in headless Chromium (SwiftShader) at 800×600 on
// the render benchmark's page with scalePage.js: ms to the first image, ms until the detail is complete (every brick in view at the
// level the budget allows), ms/frame still and orbiting, the GPU bytes resident and the JS heap;
// through the store, and through the PNG atlases where the converter writes them (the atlas
// fits) and the page loads them; and vtk.js (../shared/bench/peers) on 1000×1000×200. Numbers
// only: nothing is asserted. Options: sizes (e.g. '250,1000'), frames (12), work (.bench).
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { startVite } from '../support/viteServer.js';
import { launchBrowser, serve, trustDatasetOrigins } from '../support/chromium.js';
import { storeLevelDimensions } from '../../src/shared/dataset/contract.js';
import * as renderBench from './renderBench.js';
import { SCALE_SIZES } from './scaleField.js';
import { writeStoreOnlyView } from './scaleStore.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const VIEW = { w: 800, h: 600, sd: '0.5', window: '1:255', opacity: '0.05', buildings: '0' };
/** Frames timed still and orbiting. */
const TIMED_FRAMES = 10;
/** How long a page may take to complete its detail. */
const PAGE_TIMEOUT_MS = 420000;
// bytes per voxel a store level holds on the GPU (src/render/zarrTextures.js: the code and its
// validity, RG8, and the filled codes, R8): the estimate while the renderer reports no gpuBytes
const STORE_GPU_BYTES_PER_VOXEL = 3;
const MB = 2 ** 20;

/** The grids --sizes names, checked. */
function chosenSizes(sizes) {
  const names = sizes ? String(sizes).split(',') : Object.keys(SCALE_SIZES);
  for (const name of names)
    if (!SCALE_SIZES[name])
      throw new Error(`--sizes ${sizes}: "${name}" is none of ${Object.keys(SCALE_SIZES)}`);
  return names.map((name) => SCALE_SIZES[name]);
}

/** Writes the dataset in scaleChild.js under nice: what it took (its printed JSON). */
function writeDataset(folder, dimensions, frames) {
  const output = execFileSync(
    process.execPath,
    [path.join(root, 'tools/bench/scaleChild.js'), folder, dimensions.join('x'), String(frames)],
    { encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] },
  );
  return JSON.parse(output.trim().split('\n').at(-1));
}

/** The GPU bytes of what the page shows: the renderer's count, else an estimate. */
function gpuBytes(dataset, detail) {
  if (detail?.bricks?.gpuBytes !== undefined) return { bytes: detail.bricks.gpuBytes, est: false };
  if (!detail) {
    // a PNG atlas: one RGBA8 texel per voxel (an estimate: the renderer reports nothing)
    return { bytes: dataset.atlas.width * dataset.atlas.height * 4, est: true };
  }
  const size = storeLevelDimensions(dataset.grid.dimensions, dataset.store.levels)[detail.level];
  return { bytes: size[0] * size[1] * size[2] * STORE_GPU_BYTES_PER_VOXEL, est: true };
}

/** The renderer's brick counts as one text. */
function brickCounts({ resident, loading, wanted }) {
  return `${resident} resident, ${loading} loading, ${wanted} wanted`;
}

/** Why the page cannot load the dataset's PNG atlas (larger than its GPU's 2D textures), or null. */
async function atlasTooLarge(page, dataset, routes) {
  if (!dataset.atlas || routes['/store.zarr/']) return null;
  const largest = await page.evaluate(() => {
    const gl = globalThis.document.createElement('canvas').getContext('webgl2');
    return gl.getParameter(gl.MAX_TEXTURE_SIZE);
  });
  const { width, height } = dataset.atlas;
  return Math.max(width, height) > largest
    ? `the PNG path does not load: its ${width}×${height} atlas is more than this GPU's ${largest}-pixel textures`
    : null;
}

/**
 * Waits for the page's detail to complete. Past the timeout a page that has drawn is measured as
 * it is (its completeMs says so); one that never drew fails with what the page said (less the
 * 404s of chunks never written, which are missing bricks).
 */
async function waitComplete(page, said, label) {
  const done = await page
    .waitForFunction('globalThis.scaleTimes?.complete != null', {
      timeout: PAGE_TIMEOUT_MS,
      polling: 200,
    })
    .then(() => true)
    .catch(() => false);
  if (done || (await page.evaluate(() => globalThis.scaleTimes?.firstImage != null))) return;
  const errors = said.filter((text) => !text.includes('404'));
  throw new Error(
    `${label}: the scale page drew nothing in ${PAGE_TIMEOUT_MS / 1000} s; it said: ${errors.join('; ') || 'nothing'}`,
  );
}

/** The page's numbers once its detail is complete (or the wait is over). */
async function pageNumbers(page, dataset) {
  const times = await page.evaluate(() => globalThis.scaleTimes);
  const state = await page.evaluate(() => globalThis.scaleState());
  const still = await page.evaluate((n) => globalThis.scaleFrames(n, false), TIMED_FRAMES);
  const orbiting = await page.evaluate((n) => globalThis.scaleFrames(n, true), TIMED_FRAMES);
  const { JSHeapUsedSize } = await page.metrics();
  const gpu = gpuBytes(dataset, state.detail);
  return {
    firstImageMs: Math.round(times.firstImage),
    completeMs:
      times.complete === null
        ? `not within ${PAGE_TIMEOUT_MS / 1000} s`
        : Math.round(times.complete),
    level: state.detail ? `${state.detail.level} (finest ${state.detail.finest})` : 'atlas',
    stillMs: `${still.median.toFixed(1)} (p95 ${still.p95.toFixed(1)})`,
    orbitMs: `${orbiting.median.toFixed(1)} (p95 ${orbiting.p95.toFixed(1)})`,
    ...(state.detail?.bricks ? { bricks: brickCounts(state.detail.bricks) } : {}),
    [gpu.est ? 'gpuMBEstimate' : 'gpuMB']: +(gpu.bytes / MB).toFixed(1),
    jsHeapMB: +(JSHeapUsedSize / MB).toFixed(1),
  };
}

/** One dataset in the page (routes: what the data server serves): the numbers of the header. */
async function measurePage(vitePort, { routes, dataset, label, screenshot }) {
  const data = await serve(routes);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage();
    const said = [];
    page.on('pageerror', (error) => said.push(error.message));
    page.on('console', (message) => message.type() === 'error' && said.push(message.text()));
    await page.setViewport({ width: VIEW.w, height: VIEW.h });
    const query = new URLSearchParams({ dataset: `${data.origin}/`, ...VIEW });
    // the watcher of scalePage.js, in place before the page's scripts start the scene
    await page.evaluateOnNewDocument(`import('/tools/bench/scalePage.js')`);
    await trustDatasetOrigins(page, [data.origin]);
    await page.goto(`http://127.0.0.1:${vitePort}/tools/bench/render.html?${query}`);
    const tooLarge = await atlasTooLarge(page, dataset, routes);
    if (tooLarge) return { failed: tooLarge };
    await waitComplete(page, said, label);
    const numbers = await pageNumbers(page, dataset);
    if (screenshot) await page.screenshot({ path: screenshot });
    return numbers;
  } finally {
    await browser.close();
    await data.close();
  }
}

/** A measurement that may fail (a PNG atlas the GPU cannot take): its numbers or its error. */
async function attempt(measure) {
  try {
    return await measure();
  } catch (error) {
    return { failed: error.message.slice(0, 300) };
  }
}

/** The store path: the dataset itself, or a store-only view of it when it has PNG frames too. */
function storeRoutes(folder, dataset) {
  if (!dataset.atlas) return { routes: { '/': folder }, dataset };
  const view = `${folder}-store-only`;
  const viewed = writeStoreOnlyView(view, dataset);
  return {
    routes: { '/store.zarr/': path.join(folder, 'store.zarr'), '/': view },
    dataset: viewed,
  };
}

/** vtk.js on the PNG dataset, by the render benchmark's own peer run (renderBench.js). */
async function measureVtk(folder, work, screenshot) {
  if (!renderBench.measurePeer)
    return {
      failed:
        'tools/bench/renderBench.js does not export measurePeer (the peer run of ../shared/bench/peers); export it to time vtk.js here',
    };
  const peer = await renderBench.measurePeer(work, {
    dataset: folder,
    size: `${VIEW.w}x${VIEW.h}`,
    ...VIEW,
    frames: String(TIMED_FRAMES),
    screenshot,
  });
  if (!peer) return { failed: '../shared/bench/peers is not there' };
  return { renderer: peer.peer, ms: `${peer.msPerFrame.median} (p95 ${peer.msPerFrame.p95})` };
}

/** Every number of one grid: keys of the result, one row each. */
async function benchSize(vitePort, dimensions, { frames, work }) {
  const label = dimensions.join('x');
  const folder = path.resolve(work, label);
  const written = writeDataset(folder, dimensions, frames);
  const dataset = JSON.parse(fs.readFileSync(path.join(folder, 'dataset.json'), 'utf8'));
  const rows = {
    [`${label} convert`]: {
      frames,
      sPerFrame: +(written.store.seconds / frames).toFixed(2),
      peakRssMB: Math.round(written.store.peakRssMB),
      storeMB: +(written.store.bytes / 1e6).toFixed(1),
      levels: dataset.store.levels,
      ...(written.png
        ? { pngSPerFrame: +(written.png.seconds / frames).toFixed(2) }
        : { png: 'none (no atlas fits)' }),
    },
  };
  const store = storeRoutes(folder, dataset);
  const shot = (name) => path.join(work, `${label}-${name}.png`);
  rows[`${label} store`] = await attempt(() =>
    measurePage(vitePort, { ...store, label, screenshot: shot('store') }),
  );
  if (dataset.atlas) {
    rows[`${label} png`] = await attempt(() =>
      measurePage(vitePort, { routes: { '/': folder }, dataset, label, screenshot: shot('png') }),
    );
    if (label === SCALE_SIZES[1000].join('x'))
      rows[`${label} vtk.js`] = await attempt(() => measureVtk(folder, work, shot('vtk')));
  }
  return rows;
}

export async function scaleBench({ work = '.bench', sizes, frames = 12 } = {}) {
  const folder = path.resolve(work, 'scale');
  fs.mkdirSync(folder, { recursive: true });
  const count = Number(frames);
  if (!(Number.isInteger(count) && count >= 1))
    throw new Error(`--frames ${frames}: expected a whole number of frames, 1 or more`);
  const grids = chosenSizes(sizes);
  const vite = await startVite();
  const result = { part: 'scale', view: `${VIEW.w}x${VIEW.h}, sd ${VIEW.sd}, no buildings` };
  try {
    for (const dimensions of grids)
      Object.assign(
        result,
        await benchSize(vite.port, dimensions, {
          frames: count,
          work: folder,
        }),
      );
  } finally {
    await vite.close();
  }
  return result;
}
