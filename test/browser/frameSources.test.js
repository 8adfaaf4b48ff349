// A frame source is one module and one line of the registry (src/frames/index.js): a procedural
// source, written here in test code only and added to FRAME_SOURCES before the viewer starts,
// makes a dataset's frames without any file, and the viewer draws it, probes it and counts its
// histogram as it does for PNG atlases; nothing is fetched for its frames. Its GPU half is one
// module, its sampler and one line of the volume sources' registry (src/render/sources/): a
// source added there in test code computes the same field in GLSL, reading no texture.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, coverage, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { differingPixels, viewerDrawn, viewerPicture } from '../helpers/viewerPage.js';
import { readPng, writePng } from '../../tools/io/pngFile.js';
import { atlasPixel } from '../../src/shared/atlasLayout.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';
import { assertWithinBudget } from '../helpers/golden.js';
import { REPOSITORY } from '../helpers/sharedData.js';

// runs in the page before its scripts: the procedural source, first in the registry
function addProceduralSource() {
  globalThis.proceduralReady = import('/src/frames/index.js').then(({ FRAME_SOURCES }) => {
    const sizes = [8, 6, 3];
    const field = () => {
      const [nx, ny, nz] = sizes;
      const codes = new Uint8Array(nx * ny * nz);
      // a ramp along x, the warmest at the top layer
      for (let k = 0; k < nz; k++)
        for (let j = 0; j < ny; j++)
          for (let i = 0; i < nx; i++) codes[i + nx * (j + ny * k)] = 1 + 30 * i + 10 * k;
      return codes;
    };
    const counts = (codes) => {
      const histogram = new Float64Array(256);
      for (const code of codes) if (code) histogram[code]++;
      return histogram;
    };
    globalThis.proceduralCode = (i, j, k) => field()[i + sizes[0] * (j + sizes[1] * k)];
    FRAME_SOURCES.unshift({
      kind: 'procedural',
      accepts: (url) => url.includes('/procedural/'),
      arrive: async () => true,
      codes: async () => field(),
      histogram: async () => counts(field()),
      decode: async (url) => ({
        volume: { codes: field(), sizes, spacings: [1, 1, 1], name: `the procedural frame ${url}` },
      }),
    });
  });
}

// runs in the page before its scripts: a volume source whose sampler is the procedural field
// itself, first in the registry (its chunk added to the shaders' chunks)
function addProceduralGpuSource() {
  globalThis.proceduralGpuReady = Promise.all([
    import('/src/render/sources/index.js'),
    import('/src/render/shaders.js'),
  ]).then(([{ VOLUME_SOURCES }, { CHUNKS }]) => {
    CHUNKS['sources/procedural'] = `
      // the ramp of the page half's codes, 1 + 30 i + 10 k at voxel centres, linear between them
      vec2 sourceSample(vec3 position, vec3 voxels) {
        vec3 voxel = clamp(position * voxels - 0.5, vec3(0.0), voxels - 1.0);
        return vec2((1.0 + 30.0 * voxel.x + 10.0 * voxel.z) / 255.0, 1.0);
      }
      void sourceRay(vec3 stepTC) {}
      float sourceStride(float advance) { return 1.0; }`;
    globalThis.proceduralDraws = 0;
    VOLUME_SOURCES.unshift({
      name: 'procedural',
      chunk: 'sources/procedural',
      prepare: ({ frame }) => {
        if (!frame.url.includes('/procedural/')) return null;
        globalThis.proceduralDraws++;
        return { defines: {}, mask: true, blocks: null, detail: null, bind() {} };
      },
    });
  });
}

// the same codes as a PNG atlas, the reference the procedural frames are held to
function writeCodesAsPng(frame, atlas) {
  const { width, height } = readPng(frame);
  const rgba = new Uint8Array(width * height * 4);
  const [nx, ny, nz] = [8, 6, 3];
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const [column, row] = atlasPixel(atlas, i, j, k);
        const p = 4 * (row * width + column);
        rgba.fill(1 + 30 * i + 10 * k, p, p + 3);
        rgba[p + 3] = 255;
      }
  writePng(frame, rgba, width, height, 4);
}

test(
  'a frame source added in test code draws in the viewer',
  { skip: browserSkip, timeout: 240000 },
  async () => {
    const folder = path.join(REPOSITORY, `public/datasets/.frame-source-${process.pid}`);
    fs.rmSync(folder, { recursive: true, force: true });
    fs.mkdirSync(folder, { recursive: true });
    process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
    const variant = smallDatasetVariants(folder);
    variant('generated', (dataset) => (dataset.variables.temperature.frames = ['procedural/0']));
    let atlas;
    let frame;
    variant('png', (dataset) => {
      atlas = dataset.atlas;
      frame = dataset.variables.temperature.frames[0];
    });
    writeCodesAsPng(path.join(folder, 'png', frame), atlas);
    const vite = await startVite();
    const browser = await launchBrowser();
    const look = async (name, { gpu = false } = {}) => {
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      const fetched = [];
      page.on(
        'request',
        (request) => request.url().includes('/procedural/0') && fetched.push(request.url()),
      );
      await page.evaluateOnNewDocument(addProceduralSource);
      if (gpu) await page.evaluateOnNewDocument(addProceduralGpuSource);
      await page.setViewport({ width: 1000, height: 700 });
      await page.goto(
        `${vite.origin}/?dataset=datasets/${path.basename(folder)}/${name}/&hide=wind`,
      );
      await viewerDrawn(page);
      const picture = await viewerPicture(page);
      const seen = await page.evaluate(async () => {
        const { probe, frames } = window.canyonViewer;
        const canvas = document.querySelector('#scene canvas');
        const hits = [];
        for (const [x, y] of [
          [0.5, 0.5],
          [0.4, 0.45],
          [0.6, 0.55],
          [0.45, 0.6],
        ])
          hits.push(await probe.probeAt(canvas.width * x, canvas.height * y));
        const histogram = await frames.histogram(0);
        return {
          gpuDraws: globalThis.proceduralDraws ?? null,
          hits: hits.map((hit) => hit && { kind: hit.kind, value: hit.value, voxel: hit.voxel }),
          histogram: Array.from(histogram),
        };
      });
      await page.close();
      return { picture, seen, errors, fetched };
    };
    try {
      const procedural = await look('generated');
      const png = await look('png');
      const gpu = await look('generated', { gpu: true });
      assert.deepEqual([...procedural.errors, ...png.errors, ...gpu.errors], []);
      assert.deepEqual(procedural.fetched, [], 'nothing fetched for a procedural frame');
      assert.equal(
        differingPixels(procedural.picture, png.picture),
        0,
        'the same picture as its PNG',
      );
      assert.ok(coverage(png.picture.data, [0, 0, 0], 30) > 0.01, 'the volume is drawn');
      assert.deepEqual(procedural.seen, png.seen);
      // the GPU half's own sampler: the same field, interpolated in floats instead of by the
      // texture unit, so within the goldens' budget rather than pixel for pixel
      assert.ok(gpu.seen.gpuDraws > 0, 'the volume source added in test code draws');
      assertWithinBudget('frame-source-gpu', gpu.picture, png.picture, await browser.version());
      assert.deepEqual({ ...gpu.seen, gpuDraws: null }, { ...png.seen, gpuDraws: null });
      assert.ok(
        png.seen.hits.some((hit) => hit?.kind === 'volume'),
        'a probe hits the volume',
      );
      assert.equal(
        procedural.seen.histogram.reduce((a, b) => a + b, 0),
        8 * 6 * 3,
      );
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
