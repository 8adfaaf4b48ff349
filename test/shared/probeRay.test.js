import test from 'node:test';
import assert from 'node:assert/strict';
import { probeRay } from '../../src/shared/probeRay.js';

// 4 × 3 × 5 voxels of 2 × 2 × 1 m: code 10 + k in every column, a building (0) at (1, 1)
const grid = { dimensions: [4, 3, 5], spacing: [2, 2, 1] };
const codes = new Uint8Array(60).map((_, n) => (n % 12 === 5 ? 0 : 10 + Math.floor(n / 12)));

test('a ray straight down stops in the first voxel opaque enough', () => {
  const down = [0, 0, -1];
  // every code opaque: the top voxel of the column
  const top = probeRay(codes, grid, [3, 1, 10], down, () => 1);
  assert.deepEqual(top.voxel, [1, 0, 4]);
  assert.equal(top.code, 14);
  // only codes ≤ 12 visible, fully: the third layer from the bottom
  const low = probeRay(codes, grid, [3, 1, 10], down, (code) => (code <= 12 ? 1 : 0));
  assert.deepEqual(low.voxel, [1, 0, 2]);
  assert.ok(low.position[2] > 2 && low.position[2] < 3, `${low.position}`);
  // faint everywhere (0.2 a voxel): half-way to opaque after about 3.1 voxels of path
  const faint = probeRay(codes, grid, [3, 1, 10], down, () => 0.2);
  assert.deepEqual(faint.voxel, [1, 0, 1]);
  assert.equal(top.rule, 'opacity');
  // the building's column is missing all the way down: the ray meets the ground in its cell
  const building = probeRay(codes, grid, [3, 3, 10], down, () => 1);
  assert.deepEqual(building, { rule: 'ground', position: [3, 3, 0], distance: 10, cell: [1, 1] });
  // a building in front (maxMetres) ends the ray before the volume or the ground shows
  assert.equal(
    probeRay(codes, grid, [3, 1, 10], down, () => 1, { maxMetres: 4.5 }),
    null,
  );
  // outside the box: the ground beyond the grid, in no cell
  const outside = probeRay(codes, grid, [30, 1, 10], down, () => 1);
  assert.deepEqual(outside, { rule: 'ground', position: [30, 1, 0], distance: 10, cell: null });
});

test('a clear volume: the ground under a street, else the first voxel of a ray to the sky', () => {
  // nothing visible: the ray goes down to the ground through cell (1, 0)
  const street = probeRay(codes, grid, [3, 1, 10], [0.05, 0, -1], () => 0);
  assert.equal(street.rule, 'ground');
  assert.deepEqual(street.cell, [1, 0]);
  assert.ok(Math.abs(street.position[0] - 3.5) < 1e-9 && street.position[2] === 0);
  // faint (0.01 a voxel): 5 voxels of it are not half opaque either
  assert.equal(probeRay(codes, grid, [3, 1, 10], [0, 0, -1], () => 0.01).rule, 'ground');
  // through the box and on to the ground beyond it: the faint volume it crossed, not the ground
  const beyond = probeRay(codes, grid, [7, 1, 4.5], [1, 0, -0.2], () => 0);
  assert.deepEqual([beyond.rule, beyond.voxel], ['first', [3, 0, 4]]);
  // a ray going up through the box: the first voxel with a value it crosses
  const sky = probeRay(codes, grid, [3, 1, 0.5], [0, 0.2, 1], () => 0);
  assert.equal(sky.rule, 'first');
  assert.deepEqual(sky.voxel, [1, 0, 0]);
  assert.equal(sky.code, 10);
  // a shape in front of the ground (maxMetres): the ray never reaches it, and the first voxel
  // along it is all there is (the probe prefers the shape: nothing made it opaque)
  const ended = probeRay(codes, grid, [3, 1, 10], [0, 0, -1], () => 0, { maxMetres: 9 });
  assert.deepEqual([ended.rule, ended.voxel], ['first', [1, 0, 4]]);
  // a ray above the ground going up, outside the box: nothing at all
  assert.equal(
    probeRay(codes, grid, [30, 1, 10], [0, 0, 1], () => 1),
    null,
  );
});

test('a slanted ray and uneven layers', () => {
  const slanted = probeRay(codes, grid, [-1, 1, 4.5], [1, 0, 0], () => 1);
  assert.deepEqual(slanted.voxel, [0, 0, 4]);
  assert.equal(slanted.rule, 'opacity');
  // layers 1, 1, 2, 4, 8 m thick: 6 m up is the fourth layer
  const uneven = { ...grid, spacing: [2, 2, 3.2], levels: [0.5, 1.5, 3, 6, 12] };
  const hit = probeRay(codes, uneven, [-1, 1, 6], [1, 0, 0], () => 1);
  assert.deepEqual(hit.voxel, [0, 0, 3]);
});
