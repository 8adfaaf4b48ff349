// The sections' values (src/app/sectionValues.js) from a frame's voxel values: a field linear in
// height comes back as the height asked between layer centres, even and uneven layers alike; a
// vertical section is interpolated across its axis; a building's cells follow sectionSample's rule.
import test from 'node:test';
import assert from 'node:assert/strict';
import { horizontalValues, verticalValues } from '../../src/app/sectionValues.js';
import { layerCentre } from '../../src/shared/levels.js';

const even = { dimensions: [6, 5, 5], spacing: [4, 4, 4] };
const uneven = { dimensions: [6, 5, 4], spacing: [4, 4, 4], levels: [0.5, 2, 4.5, 8] };
// a building of cells i = 1, j = 2, layers 0 and 1 (8 m high on the even grid)
const inBuilding = (i, j, k) => i === 1 && j === 2 && k <= 1;

/** A field whose value is the height of the voxel's centre, plus 100 i (NaN in the building). */
const heights = (grid) => (i, j, k) => (inBuilding(i, j, k) ? NaN : layerCentre(grid, k) + 100 * i);

test('a horizontal section between layer centres is linear in height, even and uneven', () => {
  for (const [grid, metres, layers] of [
    [even, 3, [0, 1]],
    [even, 13, [2, 3]],
    [uneven, 3.25, [1, 2]],
    [uneven, 6, [2, 3]],
  ]) {
    const section = horizontalValues(heights(grid), grid, metres);
    assert.deepEqual([section.sample.lower, section.sample.upper], layers);
    assert.equal(section.sample.rule, 'between');
    for (const j of [0, 4])
      for (const i of [0, 3, 5])
        assert.ok(Math.abs(section.values[i + 6 * j] - (metres + 100 * i)) < 1e-4, `${metres} m`);
    assert.deepEqual(section.extent, [
      [0, 24],
      [0, 20],
    ]);
  }
});

test('below the first centre the first layer as it is; the probe reads the layer holding it', () => {
  const section = horizontalValues(heights(uneven), uneven, 0.2);
  assert.equal(section.sample.rule, 'below');
  assert.equal(section.values[0], 0.5);
  assert.equal(section.layer, 0);
  assert.equal(horizontalValues(heights(even), even, 9).layer, 2);
});

test("above a building's roof its neighbour stands in; below the roof, missing", () => {
  const at = (metres) => horizontalValues(heights(even), even, metres).values[1 + 6 * 2];
  // the roof at 8 m: 9 m lies in layer 2 (8..12 m), 7 m in layer 1, inside the building
  assert.ok(Math.abs(at(9) - (10 + 100)) < 1e-4);
  assert.ok(Number.isNaN(at(7)));
  assert.ok(Number.isNaN(at(3)));
});

test('a vertical section is interpolated across its axis, each row a layer', () => {
  // across x at 10 m: cell 2's centre, as it is
  const field = (i, j, k) => (inBuilding(i, j, k) ? NaN : 4 * i + 2 + 1000 * k + 10 * j);
  const centre = verticalValues(field, even, 0, 10);
  assert.equal(centre.sample.rule, 'centre');
  assert.equal(centre.values[0], 10);
  const between = verticalValues(field, even, 0, 7);
  assert.deepEqual([between.width, between.height, between.cell], [5, 5, 1]);
  assert.deepEqual(between.extent, [
    [0, 20],
    [0, 20],
  ]);
  // value c + across r: along y (c = j), row r = layer k
  assert.ok(Math.abs(between.values[3 + 5 * 2] - (7 + 30 + 2000)) < 1e-3);
  // across y at 9 m: between rows j = 1 and 2 (centres 6, 10); the building at j = 2, i = 1: 9 m
  // lies in j = 2 (8..12 m), so layers 0 and 1 there are missing, layer 2 not
  const across = verticalValues(field, even, 1, 9);
  assert.ok(Number.isNaN(across.values[1 + 6 * 0]));
  assert.ok(Math.abs(across.values[1 + 6 * 2] - (4 + 2 + 2000 + 10 * 1.75)) < 1e-3);
  // uneven layers: rows resampled by height, four a layer
  assert.equal(verticalValues(field, uneven, 0, 7).height, 16);
});
