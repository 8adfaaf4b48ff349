import test from 'node:test';
import assert from 'node:assert/strict';
import { blockRanges } from '../../src/shared/blockRanges.js';

test('each block spans its codes and the voxels one beyond it; an empty block is [255, 0]', () => {
  // 16 × 8 × 8 voxels, two blocks of 8 along x: codes 10 in the first, 200 in the second's far
  // half, nothing in the second's near half
  const [nx, ny, nz] = [16, 8, 8];
  const codes = new Uint8Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) codes[i + nx * (j + ny * k)] = i < 8 ? 10 : i >= 12 ? 200 : 0;
  const { ranges, count } = blockRanges(codes, [nx, ny, nz]);
  assert.deepEqual(count, [2, 1, 1]);
  assert.deepEqual(Array.from(ranges), [10, 10, 10, 200], 'the second reaches back to voxel 7');
  const none = blockRanges(new Uint8Array(512), [8, 8, 8]);
  assert.deepEqual(Array.from(none.ranges), [255, 0]);
});
