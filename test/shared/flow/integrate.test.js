// The integrator and the placement on analytic fields.
import test from 'node:test';
import assert from 'node:assert/strict';
import { VectorField, vectorFieldFromAtlas } from '../../../src/shared/flow/vectorField.js';
import { STOP, traceStreamline } from '../../../src/shared/flow/integrate.js';
import { PointGrid, placeStreamlines } from '../../../src/shared/flow/placeStreamlines.js';
import { gridSeeds, planeSeeds, randomSeeds } from '../../../src/shared/flow/seeds.js';
import { atlasLayout, packAtlas } from '../../../src/shared/atlasLayout.js';
import { encodeVectorField } from '../../../src/shared/valueEncoding.js';

/** A field from f(x, y, z) → [u, v, w] at voxel centres; `solid(i, j, k)` marks missing voxels. */
function field(dimensions, f, { spacing = [1, 1, 1], solid = () => false } = {}) {
  const [nx, ny, nz] = dimensions;
  const count = nx * ny * nz;
  const components = [0, 1, 2].map(() => new Float32Array(count));
  const valid = new Uint8Array(count);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const n = i + nx * (j + ny * k);
        if (solid(i, j, k)) continue;
        valid[n] = 1;
        f(i + 0.5, j + 0.5, k + 0.5).forEach((value, axis) => (components[axis][n] = value));
      }
  return new VectorField(dimensions, spacing, components, valid);
}

const distance = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

test('uniform flow: a straight line of the expected length and direction', () => {
  const uniform = field([40, 20, 10], () => [3, 4, 0]);
  const line = traceStreamline(uniform, [5, 5, 5], {
    direction: 'forward',
    step: 0.5,
    maxLength: 10,
  });
  assert.equal(line.stops[1], STOP.LENGTH);
  const last = line.points.at(-1);
  assert.ok(Math.abs(distance(last, [5, 5, 5]) - 10) < 1e-9, 'ten voxels long');
  assert.ok(Math.abs(last[0] - 5 - 6) < 1e-9 && Math.abs(last[1] - 5 - 8) < 1e-9, 'along (3, 4)');
  assert.equal(line.points.length, 21);
  assert.ok(
    line.speeds.every((speed) => Math.abs(speed - 5) < 1e-6),
    'speed 5 m/s all along',
  );
});

test('anisotropic spacing: the line follows the flow in metres, not in voxel indices', () => {
  // 1 m/s east and 1 m/s up over cells 4 m wide and 1 m tall: 4 voxels up per voxel east
  const flat = field([40, 4, 40], () => [1, 0, 1], { spacing: [4, 4, 1] });
  const line = traceStreamline(flat, [2, 2, 2], { direction: 'forward', maxLength: 4 });
  const last = line.points.at(-1);
  assert.ok(Math.abs((last[2] - 2) / (last[0] - 2) - 4) < 1e-6);
});

test('solid-body rotation: circles that close', () => {
  const centre = [25, 25];
  const rotation = field([50, 50, 4], (x, y) => [-(y - centre[1]), x - centre[0], 0]);
  const seed = [25 + 12, 25, 2];
  // one full turn is 2π·12 ≈ 75.4 voxels long
  const line = traceStreamline(rotation, seed, {
    direction: 'forward',
    step: 0.25,
    maxLength: 2 * Math.PI * 12,
  });
  const radii = line.points.map(([x, y]) => Math.hypot(x - centre[0], y - centre[1]));
  assert.ok(
    radii.every((r) => Math.abs(r - 12) < 0.01),
    'stays on the circle',
  );
  // the line ends after whole steps, a little short of the full turn: exactly where the circle
  // is at that arc length
  const travelled = (line.points.length - 1) * 0.25;
  const angle = travelled / 12;
  const expected = [25 + 12 * Math.cos(angle), 25 + 12 * Math.sin(angle), 2];
  assert.ok(distance(line.points.at(-1), expected) < 1e-3, 'on the circle where it should be');
  assert.ok(2 * Math.PI * 12 - travelled < 0.25, 'within one step of closing the circle');
});

test('flow into a wall stops at the wall; a zero field stagnates at once', () => {
  const wall = field([30, 10, 10], () => [1, 0, 0], { solid: (i) => i >= 20 });
  const line = traceStreamline(wall, [5, 5, 5], { direction: 'forward', maxLength: 100 });
  assert.equal(line.stops[1], STOP.MISSING);
  const x = line.points.at(-1)[0];
  assert.ok(x > 19 && x <= 20.5, `ends at the wall face x = 20 (within a step): ${x}`);
  const still = field([10, 10, 10], () => [0, 0, 0]);
  assert.equal(still.maxSpeed, 0);
  assert.equal(traceStreamline(still, [5, 5, 5]).points.length, 0);
  assert.deepEqual(traceStreamline(still, [5, 5, 5]).stops, [STOP.STAGNANT, STOP.STAGNANT]);
});

test('both ways: backward then forward through the seed, ending at the edges', () => {
  const uniform = field([20, 10, 10], () => [1, 0, 0]);
  const line = traceStreamline(uniform, [10, 5, 5], { direction: 'both', maxLength: 100 });
  assert.deepEqual(line.stops, [STOP.EDGE, STOP.EDGE]);
  assert.ok(line.points[0][0] < 1 && line.points.at(-1)[0] > 19, 'edge to edge');
  assert.ok(
    line.points.every((p, n) => n === 0 || p[0] > line.points[n - 1][0]),
    'in flow order',
  );
});

test('placement respects the separation distance and never seeds in buildings', () => {
  const dimensions = [60, 60, 6];
  const uniform = field(dimensions, () => [1, 0.2, 0], {
    solid: (i, j) => i >= 25 && i < 35 && j >= 25 && j < 35,
  });
  const separation = 5;
  const { lines, inBuildings } = placeStreamlines(uniform, randomSeeds(dimensions, 300, 7), {
    separation,
    maxLength: 200,
  });
  assert.ok(lines.length > 10, `${lines.length} lines`);
  assert.ok(inBuildings > 0, 'some random seeds fell in the block and were dropped');
  // no point of one line within separation × testRatio (0.5) of another line
  for (let a = 0; a < lines.length; a++) {
    const grid = new PointGrid(separation);
    for (let b = 0; b < lines.length; b++) if (b !== a) lines[b].points.forEach((p) => grid.add(p));
    for (const point of lines[a].points)
      assert.ok(!grid.near(point, separation * 0.5 - 1e-6), `line ${a} comes too close to another`);
  }
  for (const line of lines)
    for (const [x, y] of line.points)
      assert.ok(!(x > 25.5 && x < 34.5 && y > 25.5 && y < 34.5), 'no line inside the block');
});

test('seed layouts: grid, seeded random, a plane at a height', () => {
  const dimensions = [100, 50, 10];
  const grid = gridSeeds(dimensions, 1000);
  assert.ok(grid.length > 500 && grid.length < 2000);
  assert.ok(grid.every((p) => p.every((v, a) => v > 0 && v < dimensions[a])));
  assert.deepEqual(randomSeeds(dimensions, 5, 3), randomSeeds(dimensions, 5, 3), 'repeatable');
  const plane = planeSeeds(dimensions, 200, 0.45);
  assert.ok(plane.length >= 150 && plane.every((p) => p[2] === 0.45));
});

test('a wind atlas decodes to the field it encodes, missing voxels invalid', () => {
  const dimensions = [4, 3, 2];
  const count = 24;
  const u = Float32Array.from({ length: count }, (_, n) => (n % 5) - 2);
  const v = Float32Array.from({ length: count }, () => 1);
  const w = Float32Array.from({ length: count }, () => 0);
  u[7] = NaN;
  const range = [-2, 2];
  const { codes } = encodeVectorField([u, v, w], range);
  const layout = atlasLayout(dimensions);
  const image = packAtlas(codes, layout, 3);
  const rgba = new Uint8Array(layout.width * layout.height * 4);
  for (let p = 0; p < layout.width * layout.height; p++)
    rgba.set([...image.subarray(3 * p, 3 * p + 3), 255], 4 * p);
  const decoded = vectorFieldFromAtlas(rgba, layout, range, [4, 4, 4]);
  assert.equal(decoded.valid[7], 0);
  assert.ok(Math.abs(decoded.components[0][3] - u[3]) < 0.02);
  assert.ok(Math.abs(decoded.components[1][0] - 1) < 0.02);
  assert.ok(Math.abs(decoded.components[2][0]) < 0.02, 'zero stays (close to) zero');
});

test('bad input says why: a zero field, seeds that all fall in buildings', async () => {
  const { computeStreamlines } = await import('../../../src/shared/flow/streamlines.js');
  const still = field([10, 10, 4], () => [0, 0, 0]);
  assert.throws(
    () => computeStreamlines(still, {}, 'wind/000.png'),
    /wind\/000\.png is zero everywhere/,
  );
  // buildings everywhere below 3 voxels (12 m); seeds on the 2 m plane
  const low = field([10, 10, 8], () => [1, 0, 0], {
    spacing: [4, 4, 4],
    solid: (i, j, k) => k < 3,
  });
  assert.throws(
    () => computeStreamlines(low, { seeding: 'plane', height: 2, count: 20 }, 'wind'),
    /wind: all \d+ seeds fall in buildings or outside the grid \(seeding plane at 2 m\); seed higher or elsewhere/,
  );
  const lines = computeStreamlines(
    low,
    { seeding: 'plane', height: 20, count: 20, separation: 2 },
    'wind',
  );
  assert.ok(lines.lines.length > 0, 'seeding higher works');
  assert.throws(
    () => computeStreamlines(low, { seeding: 'spiral' }),
    /seeding "spiral"; give one of grid, random, plane, list/,
  );
});

test('tubes come in meshes x3dom can index with 16 bits, long lines cut to fit', async () => {
  const { tubeMesh, MAX_MESH_VERTICES } =
    await import('../../../src/shared/flow/streamlineGeometry.js');
  const line = (length, y) => ({
    points: Array.from({ length }, (_, n) => [n, y, 0]),
    speeds: Array.from({ length }, () => 1),
  });
  const lines = [line(20000, 0), line(5000, 5), line(3000, 10)];
  const meshes = tubeMesh(lines, (p) => p, [0, 2], { radius: 0.5, sides: 5 });
  assert.ok(meshes.length >= 2);
  let vertices = 0;
  for (const mesh of meshes) {
    const count = mesh.positions.length / 3;
    vertices += count;
    assert.ok(count <= MAX_MESH_VERTICES, `${count} vertices in one mesh`);
    assert.ok(
      mesh.indices.every((index) => index < count),
      'indices within the mesh',
    );
    assert.equal(mesh.normals.length, mesh.positions.length);
  }
  // every point in a ring of 5, the cut points of the long line twice
  assert.ok(vertices >= 28000 * 5 && vertices < 28010 * 5);
  const radius = Math.hypot(meshes[0].positions[1], meshes[0].positions[2]);
  assert.ok(Math.abs(radius - 0.5) < 1e-6, 'the tube has its radius');
});

test('a line into a stagnation point stops there instead of rattling about it', () => {
  // the flow converges on the plane x = 10 from both sides
  const converging = field([20, 6, 6], (x) => [10 - x, 0, 0]);
  const line = traceStreamline(converging, [2, 3, 3], { direction: 'forward', maxLength: 100 });
  assert.equal(line.stops[1], STOP.STAGNANT);
  const x = line.points.at(-1)[0];
  assert.ok(Math.abs(x - 10) <= 0.5, `stops within a step of x = 10: ${x}`);
  assert.ok(line.points.length < 30, 'not 200 points back and forth');
});
