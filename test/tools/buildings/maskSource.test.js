import test from 'node:test';
import assert from 'node:assert/strict';
import { blocksFromHeights, columnHeights } from '../../../tools/buildings/maskSource.js';
import { surfaceTriangles } from '../../../tools/buildings/geometry/buildingGeometry.js';

test('column heights count the missing voxels standing on the ground, and the others', () => {
  // 3 × 1 × 4: column 0 is 2 high, column 1 is free with a floating missing voxel, column 2 is 4
  const codes = Uint8Array.from([0, 5, 0, 0, 5, 0, 9, 0, 0, 9, 9, 0]);
  const { heights, floating } = columnHeights(codes, [3, 1, 4]);
  assert.deepEqual(Array.from(heights), [2, 0, 4]);
  assert.equal(floating, 1);
});

test('blocks merge equal heights into rectangles and make walls only where the height drops', () => {
  const [nx, ny] = [10, 8];
  const heights = new Uint16Array(nx * ny);
  // a 4 × 3 block of height 5 next to a 2 × 3 block of height 2, and a separate 1 × 1 tower
  for (let j = 1; j < 4; j++) for (let i = 1; i < 5; i++) heights[i + nx * j] = 5;
  for (let j = 1; j < 4; j++) for (let i = 5; i < 7; i++) heights[i + nx * j] = 2;
  heights[8 + nx * 6] = 7;
  const blocks = blocksFromHeights(heights, nx, ny, [4, 4, 3]);
  assert.equal(blocks.length, 2, 'touching blocks are one building, the tower another');
  const [main, tower] = blocks;
  assert.equal(main.height, 15);
  assert.equal(tower.height, 21);
  const roofs = main.surfaces.filter((s) => s.semantic === 'roof');
  assert.equal(roofs.length, 2, 'one rectangle per roof height');
  const mesh = surfaceTriangles(main.surfaces, { trustOrientation: true });
  const area = ([a, b, c]) => {
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    return (
      Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]) /
      2
    );
  };
  assert.equal(
    mesh.roof.reduce((sum, t) => sum + area(t), 0),
    18 * 16,
  );
  // walls: perimeter of the union at heights, plus the step between 5 and 2 voxels
  const wallArea = mesh.wall.reduce((sum, t) => sum + area(t), 0);
  const expected = (4 * 4 + 3 * 4 + 4 * 4) * 15 + (2 * 4 + 3 * 4 + 2 * 4) * 6 + 3 * 4 * 9;
  assert.ok(Math.abs(wallArea - expected) < 1e-9, `${wallArea} vs ${expected}`);
  // merged: the west wall of the tall block is one quad, not three
  assert.equal(
    main.surfaces.filter((s) => s.semantic === 'wall' && s.rings[0].every((p) => p[0] === 4))
      .length,
    1,
  );
  // every wall faces away from its block
  for (const triangle of mesh.wall) {
    const [a, b, c] = triangle;
    const n = [
      (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
      (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
    ];
    const middle = [(a[0] + b[0] + c[0]) / 3 + n[0] * 1e-3, (a[1] + b[1] + c[1]) / 3 + n[1] * 1e-3];
    const i = Math.floor(middle[0] / 4);
    const j = Math.floor(middle[1] / 4);
    const z = (a[2] + b[2] + c[2]) / 3;
    assert.ok(heights[i + nx * j] * 3 < z, 'the side a wall faces is lower than the wall');
  }
});
