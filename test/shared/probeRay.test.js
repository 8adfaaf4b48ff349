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
  // the building's column is missing all the way down: nothing to probe
  assert.equal(
    probeRay(codes, grid, [3, 3, 10], down, () => 1),
    null,
  );
  // a building in front (maxMetres) ends the ray before the volume shows
  assert.equal(
    probeRay(codes, grid, [3, 1, 10], down, () => 1, { maxMetres: 4.5 }),
    null,
  );
  // outside the box
  assert.equal(
    probeRay(codes, grid, [30, 1, 10], down, () => 1),
    null,
  );
});

test('a slanted ray and uneven layers', () => {
  const slanted = probeRay(codes, grid, [-1, 1, 4.5], [1, 0, 0], () => 1);
  assert.deepEqual(slanted.voxel, [0, 0, 4]);
  // layers 1, 1, 2, 4, 8 m thick: 6 m up is the fourth layer
  const uneven = { ...grid, spacing: [2, 2, 3.2], levels: [0.5, 1.5, 3, 6, 12] };
  const hit = probeRay(codes, uneven, [-1, 1, 6], [1, 0, 0], () => 1);
  assert.deepEqual(hit.voxel, [0, 0, 3]);
});
