// Where a section plane cuts the grid (src/shared/sectionSample.js): the two cells around it and
// the weight between their centres, on even and uneven layers, the first and last cells used as
// they are beyond the centres, and a building's cell standing in only where the plane is in it.
import test from 'node:test';
import assert from 'node:assert/strict';
import { axisSample, gridAxis, sampleText, sampleValue } from '../../src/shared/sectionSample.js';

const even = { dimensions: [10, 8, 5], spacing: [4, 4, 4] };
// ENVI-met-like telescoping layers: 1, 2, 3, 4 m thick
const uneven = { ...even, dimensions: [10, 8, 4], levels: [0.5, 2, 4.5, 8] };

test('the cells along an axis: centres and faces, even or by the levels', () => {
  assert.deepEqual(Array.from(gridAxis(even, 2).centres), [2, 6, 10, 14, 18]);
  assert.deepEqual(Array.from(gridAxis(even, 0).faces), [0, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40]);
  assert.deepEqual(Array.from(gridAxis(uneven, 2).faces), [0, 1, 3, 6, 10]);
  // levels are the layers' only: x and y are even whatever they are
  assert.deepEqual(Array.from(gridAxis(uneven, 1).centres).slice(0, 2), [2, 6]);
});

test('between two centres the weight is linear in metres, on even and uneven layers', () => {
  const between = axisSample(gridAxis(even, 2), 3);
  assert.deepEqual([between.lower, between.upper, between.rule], [0, 1, 'between']);
  assert.equal(between.weight, 0.25);
  assert.deepEqual(between.centres, [2, 6]);
  assert.deepEqual(between.faces, [
    [0, 4],
    [4, 8],
  ]);
  const stretched = axisSample(gridAxis(uneven, 2), 3.25);
  assert.deepEqual([stretched.lower, stretched.upper], [1, 2]);
  assert.equal(stretched.weight, (3.25 - 2) / (4.5 - 2));
  assert.equal(sampleValue(10, 20, stretched), 10 + 10 * 0.5);
});

test('at a centre, below the first and above the last: one cell, as it is, and said so', () => {
  const centre = axisSample(gridAxis(even, 2), 6);
  assert.deepEqual([centre.lower, centre.upper, centre.weight, centre.rule], [1, 1, 0, 'centre']);
  const below = axisSample(gridAxis(uneven, 2), 0.2);
  assert.deepEqual([below.lower, below.upper, below.rule], [0, 0, 'below']);
  assert.equal(sampleValue(7, 7, below), 7);
  const above = axisSample(gridAxis(even, 2), 19.5);
  assert.deepEqual([above.lower, above.upper, above.rule], [4, 4, 'above']);
  assert.equal(sampleText(axisSample(gridAxis(even, 2), 3)), 'interpolated from 2 and 6 m');
  assert.equal(sampleText(below), 'the lowest layer, centre 0.5 m');
  assert.equal(sampleText(above), 'the top layer, centre 18 m');
  assert.equal(sampleText(centre), "a layer's centre");
  assert.equal(sampleText(axisSample(gridAxis(even, 0), 1), 'cell'), 'the first cell, centre 2 m');
});

test("a building's cell: the other stands in only where the plane passes through it", () => {
  // a roof at 4 m (layer 0 inside the building): at 5 m the air of layer 1 (4..8 m); at 3 m, inside
  const roof = axisSample(gridAxis(even, 2), 5);
  assert.equal(sampleValue(NaN, 300, roof), 300);
  assert.ok(Number.isNaN(sampleValue(NaN, 300, axisSample(gridAxis(even, 2), 3))));
  // a wall beside x = 8 m (cell 2 inside): at 7 m, cell 1's air (4..8 m); at 9 m, the wall
  assert.equal(sampleValue(290, NaN, axisSample(gridAxis(even, 0), 7)), 290);
  assert.ok(Number.isNaN(sampleValue(290, NaN, axisSample(gridAxis(even, 0), 9))));
  assert.ok(Number.isNaN(sampleValue(NaN, NaN, roof)));
});
