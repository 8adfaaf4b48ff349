// The scale benchmark's generator (tools/bench/scaleStore.js): on a tiny grid crossing brick
// borders it writes a valid dataset whose store, read back with the viewer's own Zarr reader
// (openZarrArray, reading files), holds at level 0 the codes the procedural field gives, and at
// level 1 their reduction; the building blocks are missing cubes and the plume moves.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../helpers/temporary.js';
import { reduceReference } from './store/zarrRun.js';
import { openZarrArray } from '../../src/shared/zarr/zarrArray.js';
import { validateDataset } from '../../src/shared/dataset/contract.js';
import { storeOnly } from '../../src/shared/dataset/frames.js';
import { writeScaleDataset, writeStoreOnlyView } from '../../tools/bench/scaleStore.js';
import { scaleCoder } from '../../tools/bench/scaleField.js';

const DIMENSIONS = [70, 66, 10];
const FRAMES = 2;
const folder = path.join(temporaryFolder(), 'tiny');
const written = await writeScaleDataset(folder, {
  dimensions: DIMENSIONS,
  frames: FRAMES,
  threads: 0,
});

/** The viewer's reader on the local files: null where a chunk was never written. */
const read = async (url) => (fs.existsSync(url) ? new Uint8Array(fs.readFileSync(url)) : null);

test('the dataset is valid, with PNG frames while the atlas fits, and a store-only view', () => {
  const dataset = JSON.parse(fs.readFileSync(path.join(folder, 'dataset.json'), 'utf8'));
  validateDataset(dataset);
  assert.equal(dataset.variables.temperature.frames.length, FRAMES);
  for (const frame of dataset.variables.temperature.frames)
    assert.ok(fs.existsSync(path.join(folder, frame)), frame);
  assert.equal(dataset.store.levels, 2);
  const view = writeStoreOnlyView(`${folder}-store-only`, dataset);
  validateDataset(view);
  assert.ok(storeOnly(view, 'temperature'));
  assert.equal(view.atlas, undefined);
});

test('level 0 holds the procedural codes of every frame, buildings missing', async () => {
  const array = await openZarrArray(path.join(folder, 'store.zarr/0/temperature'), { read });
  assert.deepEqual(array.shape, [FRAMES, DIMENSIONS[2], DIMENSIONS[1], DIMENSIONS[0]]);
  const [nx, ny, nz] = DIMENSIONS;
  const frames = [];
  for (let t = 0; t < FRAMES; t++) {
    const codes = await array.volume([t]);
    const code = scaleCoder(DIMENSIONS, t);
    let mismatches = 0;
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++)
          if (codes[(k * ny + j) * nx + i] !== code(i, j, k)) mismatches++;
    assert.equal(mismatches, 0, `frame ${t}: ${mismatches} voxel(s) differ from the field`);
    frames.push(codes);
  }
  const missing = frames[0].filter((c) => c === 0).length;
  assert.ok(missing > 0 && missing < frames[0].length / 2, `${missing} missing voxels`);
  // a block straddles the brick border at x = 64: missing voxels on both sides of it
  const ground = frames[0].subarray(0, nx * ny);
  const sides = [63, 64].map((i) => Array.from({ length: ny }, (_, j) => ground[j * nx + i]));
  assert.ok(sides.every((column) => column.includes(0)));
  // the plume moves: the frames differ
  assert.ok(frames[0].some((c, n) => c !== frames[1][n]));
  assert.deepEqual(written.dataset.variables.temperature.clamped, { below: 0, above: 0 });
});

test('level 1 is the reduction of level 0', async () => {
  const [nx, ny, nz] = DIMENSIONS;
  const level0 = await openZarrArray(path.join(folder, 'store.zarr/0/temperature'), { read });
  const level1 = await openZarrArray(path.join(folder, 'store.zarr/1/temperature'), { read });
  const codes = new Uint8Array(FRAMES * nx * ny * nz);
  for (let t = 0; t < FRAMES; t++) codes.set(await level0.volume([t]), t * nx * ny * nz);
  const expected = reduceReference({ shape: level0.shape, codes }, false).codes;
  const size = level1.shape.slice(1).reduce((a, b) => a * b, 1);
  for (let t = 0; t < FRAMES; t++)
    assert.deepEqual(await level1.volume([t]), expected.subarray(t * size, (t + 1) * size));
});
