import test from 'node:test';
import assert from 'node:assert/strict';
import {
  gridHeight,
  heightToLayer,
  layerToHeight,
  levelFaces,
  levelMap,
} from '../../src/shared/levels.js';

// WRF-like: thin layers at the ground, thicker aloft
const centres = [25, 80, 160, 300, 550];

test('faces: each centre halfway between its faces from the bottom at 0, else the midpoints', () => {
  assert.deepEqual(Array.from(levelFaces(centres)), [0, 50, 110, 210, 390, 710]);
  assert.equal(gridHeight({ levels: centres, dimensions: [1, 1, 5], spacing: [1, 1, 142] }), 710);
  // ENVI-met's telescoping layers: 1, 1, 1.2, 1.44 m thick, exactly
  assert.deepEqual(Array.from(levelFaces([0.5, 1.5, 2.6, 3.92])), [0, 1, 2, 3.2, 4.64]);
  // centres no faces fit (the second face would lie above the second centre): midpoints
  assert.deepEqual(Array.from(levelFaces([1, 1.5, 4])), [0, 1.25, 2.75, 5.25]);
  assert.equal(gridHeight({ dimensions: [1, 1, 5], spacing: [1, 1, 2] }), 10);
  assert.deepEqual(Array.from(levelFaces([3])), [0, 6]);
});

test('a height becomes the layer coordinate the ray caster samples, and back', () => {
  centres.forEach((c, k) => assert.equal(heightToLayer(centres, c), k + 0.5));
  assert.equal(heightToLayer(centres, 0), 0);
  assert.equal(heightToLayer(centres, 710), 5);
  assert.equal(heightToLayer(centres, 120), 2.5 - 40 / 80);
  for (const height of [0, 10, 25, 60, 120, 299, 400, 710])
    assert.ok(Math.abs(layerToHeight(centres, heightToLayer(centres, height)) - height) < 1e-9);
  // evenly spaced levels are the identity of the regular grid
  const even = [1, 3, 5, 7];
  for (const height of [0, 1, 2.5, 6, 8]) assert.equal(heightToLayer(even, height), height / 2);
});

test('the level map samples that mapping over the box, 0 at the bottom and 1 at the top', () => {
  const map = levelMap(centres, 711);
  assert.equal(map[0], 0);
  assert.equal(map[710], 1);
  assert.ok(Math.abs(map[25] - 0.5 / 5) < 1e-6);
  assert.ok(Math.abs(map[300] - 3.5 / 5) < 1e-6);
  for (let i = 1; i < map.length; i++) assert.ok(map[i] > map[i - 1]);
});

test('streamlines on uneven levels: vertical speed per layer thickness, seeds at their heights', async () => {
  const { VectorField } = await import('../../src/shared/flow/vectorField.js');
  const { seedsFor, streamlineOptions } =
    await import('../../src/shared/flow/streamlineOptions.js');
  const { metresPerLayer } = await import('../../src/shared/levels.js');
  // two layers, 1 m and 4 m thick: centres 0.5 and 3 m; a wind rising at 1 m/s
  const levels = [0.5, 3];
  const ones = new Float32Array(2).fill(1);
  const field = new VectorField(
    [1, 1, 2],
    [2, 2, 2.5],
    [ones, ones, ones],
    new Uint8Array([1, 1]),
    levels,
  );
  assert.equal(metresPerLayer(levels, 1), 2.5);
  const { voxels } = field.sample([0.5, 0.5, 1]);
  assert.deepEqual(voxels, [0.5, 0.5, 1 / 2.5]);
  const seeds = seedsFor(
    streamlineOptions({ seeding: 'plane', height: 3, count: 1 }),
    [1, 1, 2],
    [2, 2, 2.5],
    levels,
  );
  assert.deepEqual(seeds, [[0.5, 0.5, 1.5]]);
});
