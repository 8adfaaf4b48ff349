// The chunks the viewer's tools read of a large store's frame (src/app/frameVolume.js): only
// those their region crosses.
import test from 'node:test';
import assert from 'node:assert/strict';
import { regionChunks } from '../../src/frames/storeFrames.js';

const dimensions = [300, 200, 100];
const shape = [64, 64, 64];
const keys = (region) => [...regionChunks(region, dimensions, shape).keys()].sort();

test('a region is the chunks its voxels, columns, layers and planes cross', () => {
  assert.deepEqual(
    keys([
      {
        voxels: [
          [0, 0, 0],
          [63, 63, 63],
          [64, 0, 99],
        ],
      },
    ]),
    ['0,0,0', '1,0,1'],
  );
  assert.deepEqual(keys([{ column: [130, 70] }]), ['2,1,0', '2,1,1']);
  // a layer: every chunk across x and y at its height (5 × 4)
  assert.equal(keys([{ layer: 70 }]).length, 20);
  assert.ok(keys([{ layer: 70 }]).every((key) => key.endsWith(',1')));
  // a vertical section across x at cell 200: y and z of chunk column 3
  const across = ['3,0,0', '3,0,1', '3,1,0', '3,1,1', '3,2,0', '3,2,1', '3,3,0', '3,3,1'];
  assert.deepEqual(keys([{ plane: [0, 200] }]), across);
  assert.deepEqual(keys([{ plane: [1, 10] }]).length, 5 * 2);
  // parts add up, each chunk once
  assert.equal(keys([{ column: [0, 0] }, { voxels: [[1, 1, 1]] }]).length, 2);
});
