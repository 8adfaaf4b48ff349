import test from 'node:test';
import assert from 'node:assert/strict';
import { framedRegion } from '../../src/shared/framedRegion.js';
import { sceneBox } from '../../src/shared/sceneMarkup.js';

const close = (a, b, tolerance = 1e-9) => a.every((value, n) => Math.abs(value - b[n]) < tolerance);

/** A dataset.json of a grid (nx, ny, nz cells of `spacing` metres) with buildings. */
function dataset(dimensions, spacing, buildingsExtent, extra = {}) {
  return { grid: { dimensions, spacing, ...extra }, buildingsExtent };
}

test("PALM's test district: its four blocks (to 40 m) and the air up to 80 m, not the 122 m box", () => {
  const palm = dataset([20, 20, 61], [2, 2, 2], [0, 0, 0, 40, 40, 40]);
  const region = framedRegion(sceneBox(palm), palm);
  assert.deepEqual(region, { min: [0, 0, 0], max: [40, 40, 80] });
});

test('buildings over most of the box: the whole box (the sample district keeps its view)', () => {
  const sample = dataset([250, 250, 25], [4, 4, 4], [123.7, 123.33, 0, 876.94, 876.74, 79]);
  const box = sceneBox(sample);
  assert.equal(framedRegion(box, sample), box);
});

test('no buildings, or buildings off the grid: the whole box', () => {
  const wrf = dataset([10, 8, 27], [30000, 30000, 584]);
  const box = sceneBox(wrf);
  assert.equal(framedRegion(box, wrf), box);
  const off = dataset([10, 10, 10], [10, 10, 10], [500, 500, 0, 600, 600, 20]);
  assert.deepEqual(framedRegion(sceneBox(off), off), sceneBox(off));
});

test('a district in a large domain: its extent widened by its tallest building, to twice its height', () => {
  const les = dataset([500, 500, 100], [10, 10, 20], [2000, 1500, 0, 2600, 2200, 50]);
  const region = framedRegion(sceneBox(les), les);
  assert.deepEqual(region, { min: [1950, 1450, 0], max: [2650, 2250, 100] });
});

test('the region stays inside the box', () => {
  const edge = dataset([100, 100, 50], [10, 10, 10], [0, 900, 0, 100, 1000, 60]);
  const region = framedRegion(sceneBox(edge), edge);
  assert.deepEqual(region, { min: [0, 840, 0], max: [160, 1000, 120] });
});

test('flat footprints keep at least the lowest three layers, even or uneven', () => {
  const flat = dataset([100, 100, 50], [10, 10, 10], [300, 300, 0, 400, 400, 0]);
  assert.deepEqual(framedRegion(sceneBox(flat), flat).max[2], 30);
  const uneven = dataset([100, 100, 4], [10, 10, 1], [300, 300, 0, 400, 400, 0], {
    levels: [1, 3, 6, 100],
  });
  // faces 0, 2, 4, 8, …: the third layer's top at 8 m
  assert.deepEqual(framedRegion(sceneBox(uneven), uneven).max[2], 8);
});

test("a turned grid's buildings are framed on the map, around their turned corners", () => {
  // a square grid turned 90° clockwise: its y axis points east, its x axis south
  const turned = dataset([100, 100, 50], [10, 10, 10], [0, 0, 0, 100, 200, 30], { rotation: 90 });
  const box = sceneBox(turned);
  const region = framedRegion(box, turned);
  // grid x 0..100 runs south (north −100..0), grid y 0..200 runs east (east 0..200); +30 each side
  assert.ok(close(region.min, [0, -130, 0], 1e-6), `${region.min}`);
  assert.ok(close(region.max, [230, 0, 60], 1e-6), `${region.max}`);
});
