import test from 'node:test';
import assert from 'node:assert/strict';
import { footprintColumns } from '../../../../tools/buildings/geometry/footprintColumns.js';
import { insideRing } from '../../../../tools/buildings/geometry/buildingGeometry.js';
import { seededRandom } from '../../../../src/shared/seededRandom.js';

/** The columns by testing every centre against every ring (the definition). */
function columnsByCentre(rings, { dimensions: [nx, ny], spacing: [dx, dy] }) {
  const cells = [];
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) {
      let inside = false;
      for (const ring of rings)
        if (insideRing(ring, (i + 0.5) * dx, (j + 0.5) * dy)) inside = !inside;
      if (inside) cells.push([i, j]);
    }
  return cells;
}

test('scan lines find the columns whose centre is inside, holes and edges on centres included', () => {
  const next = seededRandom(7);
  const grid = { dimensions: [24, 18, 1], spacing: [2, 3, 1] };
  const cases = [
    // a courtyard block; edges through cell centres (x = 5, y = 4.5)
    [
      [
        [5, 4.5],
        [41, 4.5],
        [41, 40.5],
        [5, 40.5],
      ],
      [
        [15, 15],
        [15, 30],
        [31, 30],
        [31, 15],
      ],
    ],
    // a block reaching outside the grid
    [
      [
        [-10, -10],
        [20, -10],
        [20, 70],
        [-10, 70],
      ],
    ],
  ];
  for (let n = 0; n < 20; n++) {
    const ring = [];
    for (let k = 0; k < 30; k++) {
      const angle = (2 * Math.PI * k) / 30;
      const radius = 5 + 20 * next();
      ring.push([24 + radius * Math.cos(angle), 27 + radius * Math.sin(angle)]);
    }
    cases.push([ring]);
  }
  for (const rings of cases) {
    const found = [];
    footprintColumns(rings, grid, (i, j) => found.push([i, j]));
    assert.deepEqual(found, columnsByCentre(rings, grid));
  }
});

// (the cells times the vertices, as it was, would take minutes: the timeout says so)
test('a footprint of 10⁶ vertices over 10⁴ columns', { timeout: 20000 }, () => {
  const ring = [];
  for (let k = 0; k < 1e6; k++) {
    const angle = (2 * Math.PI * k) / 1e6;
    ring.push([100 + 90 * Math.cos(angle), 100 + 90 * Math.sin(angle)]);
  }
  let count = 0;
  footprintColumns([ring], { dimensions: [100, 100, 1], spacing: [2, 2, 1] }, () => count++);
  assert.ok(Math.abs(count - Math.PI * 45 * 45) < 100);
});
