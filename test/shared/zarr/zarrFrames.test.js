// A store frame, as the renderer and the tools take it: the dataset's frames named in the store,
// its levels of detail from the store's OME-Zarr multiscales (the converter's output, served over
// HTTP), level 0 equal to the PNG atlas's codes, and the GPU side loading the coarsest level first,
// then each finer one, as far as the budget allows.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { temporaryFolder } from '../../helpers/temporary.js';
import { storeDatasets } from '../../helpers/storeDataset.js';
import { serve } from '../../../tools/support/chromium.js';
import { variableFrames } from '../../../src/shared/dataset/frames.js';
import {
  zarrFrameChunk,
  zarrFrameVolume,
  zarrLevels,
} from '../../../src/shared/zarr/zarrFrames.js';
import { openBrickStream } from '../../../src/render/bricks/brickStream.js';
import { unpackAtlas } from '../../../src/shared/atlasLayout.js';
import { loadZarrFrame } from '../../../src/render/zarrTextures.js';

const folder = temporaryFolder();
const { png, store } = storeDatasets(folder);
const dataset = JSON.parse(fs.readFileSync(path.join(store, 'dataset.json'), 'utf8'));

test('a store-only variable names its frames in the store', () => {
  assert.deepEqual(variableFrames(dataset, 'temperature'), [
    'store.zarr#temperature/0',
    'store.zarr#temperature/1',
  ]);
});

test('the levels halve the grid, and level 0 holds the PNG frame codes', async () => {
  const server = await serve({ '/': folder });
  try {
    const base = `${server.origin}/store/`;
    const levels = await zarrLevels(`${base}store.zarr`, 'temperature');
    assert.deepEqual(
      levels.map((level) => level.dimensions),
      [
        [130, 40, 12],
        [65, 20, 6],
        [33, 10, 3],
      ],
    );
    const { codes } = await zarrFrameVolume(`${base}store.zarr#temperature/1`, 0);
    const withPng = JSON.parse(fs.readFileSync(path.join(png, 'dataset.json'), 'utf8'));
    const image = PNG.sync.read(
      fs.readFileSync(path.join(png, withPng.variables.temperature.frames[1])),
    );
    assert.deepEqual(codes, unpackAtlas(image.data, withPng.atlas, 4, 1));
  } finally {
    await server.close();
  }
});

test('a store read whole on the GPU: the coarsest level first, then finer ones within the budget', async () => {
  const server = await serve({ '/': folder });
  try {
    const shown = [];
    const textures = {
      // not streamed in bricks (as a store written by others): read whole, level by level
      brickStream: async () => null,
      gl: { getParameter: () => 2048, getError: () => 0, OUT_OF_MEMORY: 1285 },
      deleteVolume() {},
      volumeTextures: (voxels, codes, dimensions) => ({ dimensions }),
      onChange: (entry) =>
        shown.push([entry.level, entry.volume.dimensions, entry.layout.numberOfSlices]),
    };
    const url = `${server.origin}/store/store.zarr#temperature/0`;
    await loadZarrFrame(textures, { url });
    assert.deepEqual(shown, [
      [2, [33, 10, 3], 3],
      [1, [65, 20, 6], 6],
      [0, [130, 40, 12], 12],
    ]);
    // a budget a quarter of which holds level 1 but not level 0 (3 bytes a voxel)
    shown.length = 0;
    await loadZarrFrame(textures, { url }, 4 * 3 * 65 * 20 * 6);
    assert.deepEqual(
      shown.map(([level]) => level),
      [2, 1],
    );
  } finally {
    await server.close();
  }
});

test("a Canyon store streams in bricks, and a chunk holds the frame's codes", async () => {
  const server = await serve({ '/': folder });
  try {
    const base = `${server.origin}/store/store.zarr`;
    const stream = await openBrickStream(base, 'temperature');
    assert.deepEqual(
      stream.grid.levels.map(({ count }) => count),
      [
        [3, 1, 1],
        [2, 1, 1],
        [1, 1, 1],
      ],
    );
    // chunk [1, 0, 0] of frame 1: x 64..127 of the grid, as the whole frame has them
    const { codes: whole } = await zarrFrameVolume(`${base}#temperature/1`, 0);
    const { codes, shape } = await zarrFrameChunk(`${base}#temperature/1`, [1, 0, 0]);
    assert.deepEqual(shape, [64, 64, 64]);
    const [nx, ny, nz] = [130, 40, 12];
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < 64; i++)
          assert.equal(codes[i + 64 * (j + 64 * k)], whole[64 + i + nx * (j + ny * k)]);
  } finally {
    await server.close();
  }
});

test("a store whose bricks' ranges are cut short says so, instead of drawing nothing", async () => {
  const cut = path.join(folder, 'cut');
  fs.cpSync(store, cut, { recursive: true });
  fs.rmSync(path.join(cut, 'store.zarr/1/temperature_minmax/c/1/0/0/0/0'));
  const server = await serve({ '/': folder });
  try {
    const stream = await openBrickStream(`${server.origin}/cut/store.zarr`, 'temperature');
    const said = new Promise((resolve) => (stream.onChange = resolve));
    assert.equal(stream.frameRanges(1), null);
    const error = await said;
    assert.match(
      error.message,
      /1\/temperature_minmax\/c\/1\/0\/0\/0\/0 is missing \(the store is incomplete/,
    );
    assert.equal(stream.frameRanges(1), null, 'not drawn, and not asked for again');
  } finally {
    await server.close();
  }
});
