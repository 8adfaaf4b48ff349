import test from 'node:test';
import assert from 'node:assert/strict';
import {
  extrudeFootprint,
  surfaceTriangles,
  triangleNormal,
  triangulatePolygon,
} from '../../../../tools/buildings/geometry/buildingGeometry.js';

const all = (mesh) => [...mesh.roof, ...mesh.wall, ...mesh.ground];
const area = ([a, b, c]) => {
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  return (
    Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]) / 2
  );
};
/** Signed volume of a closed mesh: positive when every triangle faces out. */
const volume = (triangles) =>
  triangles.reduce(
    (sum, [a, b, c]) =>
      sum +
      (a[0] * (b[1] * c[2] - b[2] * c[1]) -
        a[1] * (b[0] * c[2] - b[2] * c[0]) +
        a[2] * (b[0] * c[1] - b[1] * c[0])) /
        6,
    0,
  );
/** Every edge of a closed, consistently wound mesh appears once in each direction. */
function assertClosed(triangles) {
  const edges = new Map();
  const key = (p, q) => `${p.join(',')}>${q.join(',')}`;
  for (const [a, b, c] of triangles)
    for (const [p, q] of [
      [a, b],
      [b, c],
      [c, a],
    ])
      edges.set(key(p, q), (edges.get(key(p, q)) ?? 0) + 1);
  for (const [edge, count] of edges) {
    const [p, q] = edge.split('>');
    assert.equal(count, 1, `edge ${edge} used ${count} times in one direction`);
    assert.equal(edges.get(`${q}>${p}`), 1, `edge ${edge} has no opposite`);
  }
}
const square = (x, y, s) => [
  [x, y],
  [x + s, y],
  [x + s, y + s],
  [x, y + s],
];

test('a unit square footprint of height h is a closed box of area 1 and volume h, facing out', () => {
  for (const h of [1, 3.5, 120]) {
    const box = extrudeFootprint([square(0, 0, 1)], 0, h);
    assert.equal(box.degenerate, false);
    assert.ok(Math.abs(box.roof.reduce((sum, t) => sum + area(t), 0) - 1) < 1e-12);
    assert.ok(Math.abs(box.ground.reduce((sum, t) => sum + area(t), 0) - 1) < 1e-12);
    assert.ok(Math.abs(volume(all(box)) - h) < 1e-9 * h);
    assertClosed(all(box));
    for (const triangle of all(box)) {
      const normal = triangleNormal(triangle);
      const middle = [0, 1, 2].map(
        (axis) => (triangle[0][axis] + triangle[1][axis] + triangle[2][axis]) / 3,
      );
      const out = [middle[0] - 0.5, middle[1] - 0.5, middle[2] - h / 2];
      assert.ok(
        normal[0] * out[0] + normal[1] * out[1] + normal[2] * out[2] > 0,
        'the normal points out',
      );
    }
    for (const triangle of box.roof) assert.ok(triangleNormal(triangle)[2] > 0.999);
    for (const triangle of box.ground) assert.ok(triangleNormal(triangle)[2] < -0.999);
  }
});

test('a clockwise footprint gives the same outward box', () => {
  const box = extrudeFootprint([square(0, 0, 2).reverse()], 1, 4);
  assert.ok(Math.abs(volume(all(box)) - 12) < 1e-9);
  assertClosed(all(box));
});

test('a footprint with a hole keeps the hole, and its courtyard walls face into it', () => {
  const block = extrudeFootprint([square(0, 0, 10), square(3, 3, 4)], 0, 5);
  assert.ok(Math.abs(block.roof.reduce((sum, t) => sum + area(t), 0) - 84) < 1e-9);
  assert.ok(Math.abs(volume(all(block)) - 84 * 5) < 1e-9);
  assertClosed(all(block));
  const inside = (point, [a, b, c]) => {
    const side = (p, q) => (q[0] - p[0]) * (point[1] - p[1]) - (q[1] - p[1]) * (point[0] - p[0]);
    const [s1, s2, s3] = [side(a, b), side(b, c), side(c, a)];
    return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
  };
  assert.equal(
    block.roof.some((t) => inside([5, 5], t)),
    false,
    'no roof over the courtyard',
  );
  // the courtyard wall at x = 3 has the building west of it: it faces +x, into the courtyard
  const courtyardWall = block.wall.find((t) => t.every((p) => p[0] === 3));
  assert.ok(triangleNormal(courtyardWall)[0] > 0.999);
});

test('a concave L-shaped footprint has the volume of its area', () => {
  const l = [
    [0, 0],
    [6, 0],
    [6, 2],
    [2, 2],
    [2, 6],
    [0, 6],
  ];
  const building = extrudeFootprint([l], 0, 3);
  assert.ok(Math.abs(volume(all(building)) - 20 * 3) < 1e-9);
  assertClosed(all(building));
});

test('polygons triangulate in their own plane; degenerate and self-intersecting ones are flagged', () => {
  const wall = triangulatePolygon([
    [
      [0, 0, 0],
      [4, 0, 0],
      [4, 0, 3],
      [0, 0, 3],
    ],
  ]);
  assert.equal(wall.triangles.length, 2);
  assert.deepEqual(
    wall.normal.map((v) => Math.round(v)),
    [0, -1, 0],
  );
  for (const triangle of wall.triangles) assert.ok(triangleNormal(triangle)[1] < -0.999);
  assert.ok(Math.abs(wall.triangles.reduce((sum, t) => sum + area(t), 0) - 12) < 1e-12);
  assert.equal(
    triangulatePolygon([
      [
        [0, 0, 0],
        [1, 1, 1],
        [2, 2, 2],
      ],
    ]).degenerate,
    true,
  );
  assert.equal(
    triangulatePolygon([
      [
        [0, 0, 0],
        [1, 0, 0],
      ],
    ]).degenerate,
    true,
  );
  const bowTie = triangulatePolygon([
    [
      [0, 0, 0],
      [2, 2, 0],
      [2, 0, 0],
      [0, 2, 0],
    ],
  ]);
  assert.equal(bowTie.distorted || bowTie.degenerate, true);
});

test('LoD2 surfaces: roofs face up, floors down, and walls wound inward throughout are turned out', () => {
  const p = (x, y, z) => [x, y, z];
  // a 2 × 2 × 2 cube whose walls are all wound the wrong way (inward), as some files do
  const walls = [
    [p(0, 0, 0), p(0, 0, 2), p(2, 0, 2), p(2, 0, 0)],
    [p(2, 0, 0), p(2, 0, 2), p(2, 2, 2), p(2, 2, 0)],
    [p(2, 2, 0), p(2, 2, 2), p(0, 2, 2), p(0, 2, 0)],
    [p(0, 2, 0), p(0, 2, 2), p(0, 0, 2), p(0, 0, 0)],
  ];
  const surfaces = [
    ...walls.map((ring) => ({ semantic: 'wall', rings: [ring] })),
    { semantic: 'roof', rings: [[p(0, 0, 2), p(0, 2, 2), p(2, 2, 2), p(2, 0, 2)]] },
    { semantic: null, rings: [[p(0, 0, 0), p(0, 2, 0), p(2, 2, 0), p(2, 0, 0)]] },
  ];
  const mesh = surfaceTriangles(surfaces);
  assert.equal(mesh.ground.length, 2, 'an unnamed surface facing down is ground');
  assert.ok(Math.abs(volume(all(mesh)) - 8) < 1e-9);
  assertClosed(all(mesh));
});
