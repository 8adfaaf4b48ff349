// The pure parts of brick streaming (src/render/bricks/): which bricks a view needs at which
// level of detail, the indirection table, a slot's apron, and which bricks can show nothing.
import test from 'node:test';
import assert from 'node:assert/strict';
import { brickGrid, brickKey, childBricks } from '../../src/render/bricks/brickGrid.js';
import { selectBricks } from '../../src/render/bricks/lodSelection.js';
import { brickTable, EMPTY_FLAG } from '../../src/render/bricks/brickTable.js';
import { assembleSlot } from '../../src/render/bricks/brickAssembly.js';
import { brickRanges, emptyBrick } from '../../src/render/bricks/brickRanges.js';
import { fillMissing } from '../../src/shared/missingFill.js';
import { storeLevelDimensions } from '../../src/shared/dataset/contract.js';

/** A perspective camera at `eye` looking at the origin (model-to-clip, column-major). */
function camera(eye, { fov = Math.PI / 4, viewport = [800, 600], boxSize = [1, 1, 1] } = {}) {
  const f = 1 / Math.tan(fov / 2);
  const [near, far] = [0.01, 100];
  const aspect = viewport[0] / viewport[1];
  const projection = [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1];
  projection.push(0, 0, (2 * far * near) / (near - far), 0);
  // look-at: the view's z axis from the origin to the eye, y up (z of the model)
  const length = Math.hypot(...eye);
  const back = eye.map((c) => c / length);
  const up = [0, 0, 1];
  const right = normalise(cross(up, back));
  const upward = cross(back, right);
  const view = [
    ...[right[0], upward[0], back[0], 0],
    ...[right[1], upward[1], back[1], 0],
    ...[right[2], upward[2], back[2], 0],
    ...[-dot(right, eye), -dot(upward, eye), -dot(back, eye), 1],
  ];
  return { modelToClip: multiply(projection, view), boxSize, viewport, eye, key: eye.join() };
}
const cross = (a, b) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalise = (a) => a.map((c) => c / Math.hypot(...a));
function multiply(a, b) {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      for (let k = 0; k < 4; k++) out[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  return out;
}

const grid1000 = brickGrid(storeLevelDimensions([1000, 1000, 200], 5), 64);

test('a grid of bricks: counts per level and an octree of children', () => {
  assert.deepEqual(
    grid1000.levels.map(({ count }) => count),
    [
      [16, 16, 4],
      [8, 8, 2],
      [4, 4, 1],
      [2, 2, 1],
      [1, 1, 1],
    ],
  );
  // a brick at the grid's edge has only the children inside it
  assert.deepEqual(childBricks(grid1000, 2, [3, 3, 0]), [
    [6, 6, 0],
    [7, 6, 0],
    [6, 7, 0],
    [7, 7, 0],
    [6, 6, 1],
    [7, 6, 1],
    [6, 7, 1],
    [7, 7, 1],
  ]);
  assert.equal(brickKey(1, [2, 3, 4], 7), '7/1/2,3,4');
});

test('far away the coarse levels do; near the eye the bricks are fine', () => {
  const far = selectBricks(grid1000, camera([0, -40, 20]));
  assert.ok(
    far.leaves.every((leaf) => leaf.level >= 2),
    'a far district needs no fine level',
  );
  // 4096 voxels across 40 units, the eye by the south face: its far side at a fifth of a pixel
  const grid = brickGrid(storeLevelDimensions([4096, 4096, 256], 7), 64);
  const near = selectBricks(grid, camera([0, -21, 3], { boxSize: [40, 40, 2.5] }));
  const levels = near.leaves.map((leaf) => leaf.level);
  assert.equal(Math.min(...levels), 0, 'the bricks by the eye are at full resolution');
  assert.ok(Math.max(...levels) > 0, 'those far off stay coarse');
  // every leaf's voxels cover about a pixel or less, unless at level 0
  for (const leaf of near.leaves)
    assert.ok(leaf.level === 0 || leaf.pixels <= 1, JSON.stringify(leaf));
  // what to load comes coarse first, and nearest first within a level
  for (let n = 1; n < near.needed.length; n++) {
    const [a, b] = [near.needed[n - 1], near.needed[n]];
    assert.ok(a.level > b.level || (a.level === b.level && a.distance <= b.distance));
  }
});

test('bricks outside the view are left out, and the pool bounds the bricks chosen', () => {
  // looking at the box's corner from close by: much of it is behind or beside the view
  const view = camera([0.45, -0.45, 0.45].map((c) => c * 1.02));
  const all = selectBricks(grid1000, view);
  const leaves = all.leaves.filter((leaf) => !leaf.empty);
  const covered = leaves.reduce((sum, leaf) => sum + 8 ** leaf.level, 0);
  assert.ok(covered < 16 * 16 * 4, 'some of the grid is out of view');
  const bounded = selectBricks(grid1000, camera([0, -0.9, 0.3]), { capacity: 40 });
  assert.ok(bounded.needed.length <= 40, `${bounded.needed.length} bricks for a pool of 40`);
  assert.ok(bounded.leaves.some((leaf) => leaf.level < grid1000.coarsest));
});

test('bricks that show nothing are leaves, never split nor loaded', () => {
  const empty = (level, b) => b[0] >= grid1000.levels[level].count[0] >> 1;
  const chosen = selectBricks(grid1000, camera([0, -0.9, 0.3]), { empty });
  assert.ok(chosen.leaves.some((leaf) => leaf.empty));
  for (const leaf of chosen.leaves.filter((l) => l.empty)) assert.ok(empty(leaf.level, leaf.b));
  assert.ok(chosen.needed.every(({ level, b }) => !empty(level, b)));
});

test('the table points each brick at its slot, or a coarser resident one until it comes', () => {
  const grid = brickGrid(storeLevelDimensions([128, 64, 64], 2), 64);
  const leaves = [
    { level: 0, b: [0, 0, 0], empty: false },
    { level: 0, b: [1, 0, 0], empty: false },
  ];
  const resident = new Map([
    ['0/0,0,0', [3, 1, 0]],
    ['1/0,0,0', [0, 0, 2]],
  ]);
  const { table, drawn, waiting, levels } = brickTable(
    grid,
    leaves,
    (level, b) => resident.get(brickKey(level, b)) ?? null,
  );
  assert.deepEqual([...table], [3, 1, 0, 1, 0, 0, 2, 2]);
  assert.deepEqual({ drawn, waiting, levels }, { drawn: 1, waiting: 1, levels: [1, 0] });
  const empty = brickTable(grid, [{ level: 1, b: [0, 0, 0], empty: true }], () => null);
  assert.deepEqual([...empty.table], [0, 0, 0, EMPTY_FLAG + 2, 0, 0, 0, EMPTY_FLAG + 2]);
});

test("a slot's apron holds its neighbours' voxels, or repeats the grid's edge", () => {
  const B = 4;
  const size = [7, 5, 4];
  const grid = brickGrid([size], B);
  const codes = new Uint8Array(7 * 5 * 4).map((_, n) => (n % 11 === 0 ? 0 : 1 + (n % 200)));
  const whole = (i, j, k) => {
    const [x, y, z] = [i, j, k].map((c, axis) => Math.min(Math.max(c, 0), size[axis] - 1));
    return codes[x + 7 * (y + 5 * z)];
  };
  const brick = (b) => {
    const out = new Uint8Array(B ** 3);
    for (let k = 0; k < B; k++)
      for (let j = 0; j < B; j++)
        for (let i = 0; i < B; i++) {
          const [x, y, z] = [i + b[0] * B, j + b[1] * B, k + b[2] * B];
          if (x < 7 && y < 5 && z < 4) out[i + B * (j + B * k)] = codes[x + 7 * (y + 5 * z)];
        }
    return out;
  };
  const slot = assembleSlot(grid, 0, [1, 0, 0], brick);
  assert.equal(slot.complete, true);
  const filled = fillMissing(codes, size);
  const side = B + 2;
  for (let k = 0; k < side; k++)
    for (let j = 0; j < side; j++)
      for (let i = 0; i < side; i++) {
        const [x, y, z] = [B - 1 + i, j - 1, k - 1];
        const at = i + side * (j + side * k);
        assert.equal(slot.mask[2 * at], whole(x, y, z), `code at ${x},${y},${z}`);
        assert.equal(slot.mask[2 * at + 1], whole(x, y, z) ? 255 : 0);
        // inside the grid the filled codes are the whole grid's
        if (
          x < 7 &&
          y >= 0 &&
          y < 5 &&
          z >= 0 &&
          z < 4 &&
          x > 0 &&
          y > 0 &&
          z > 0 &&
          x < 6 &&
          y < 4 &&
          z < 3
        )
          assert.equal(slot.occluded[at], filled[x + 7 * (y + 5 * z)], `filled at ${x},${y},${z}`);
      }
  // a neighbour not loaded: the brick's own edge, and the slot says it is to be made again
  const lone = assembleSlot(grid, 0, [1, 0, 0], (b) => (b[0] === 1 ? brick(b) : null));
  assert.equal(lone.complete, false);
  assert.equal(lone.mask[0], whole(4, 0, 0));
});

test('brick ranges take their descendants and neighbours; empty bricks show nothing', () => {
  const grid = brickGrid(storeLevelDimensions([256, 64, 64], 2), 64);
  // level 0: four bricks along x; only the last has codes, 200..210; level 1: two bricks
  const level0 = new Uint8Array(4 * 2);
  level0.set([200, 210], 6);
  const level1 = new Uint8Array(2 * 2);
  level1.set([0, 0, 205, 205], 0);
  const ranges = brickRanges(grid, [level0, level1]);
  const visibleHigh = [190 / 255, 1];
  assert.equal(emptyBrick(ranges, grid, 0, [0, 0, 0], visibleHigh), true);
  assert.equal(emptyBrick(ranges, grid, 0, [1, 0, 0], visibleHigh), true);
  // beside the warm brick: its apron reads it
  assert.equal(emptyBrick(ranges, grid, 0, [2, 0, 0], visibleHigh), false);
  assert.equal(emptyBrick(ranges, grid, 0, [3, 0, 0], visibleHigh), false);
  // the coarse brick over the warm one keeps its extreme (210, not the mean's 205)
  assert.deepEqual([ranges[1].low[1], ranges[1].high[1]], [200, 210]);
  assert.equal(emptyBrick(ranges, grid, 1, [1, 0, 0], [208 / 255, 1]), false);
  // nothing visible: every brick is empty
  assert.equal(emptyBrick(ranges, grid, 0, [3, 0, 0], null), true);
});
