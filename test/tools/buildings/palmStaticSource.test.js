// The buildings of PALM's own urban_environment case from its static driver (buildings_3d), joined
// to the run's output in its frame: the same four buildings, with roofs at 10, 20, 30 and 40 m
// above the ground, as the output's own fill gives them (--buildings mask).
import test from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { axis, writeNetcdfFile } from '../../helpers/netcdfRun.js';
import { convertOk } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { sharedData } from '../../helpers/sharedData.js';
import { readBuildingsX3d, shapeTriangles } from '../../helpers/x3dBuildings.js';
import { readDatasetJson } from '../../../tools/io/datasetReader.js';

const driver = sharedData('palm/urban_environment_static');
const output = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const folder = temporaryFolder();
const skip = driver.skip || output.skip;

/** Roof heights (the z of upward faces) and the footprint cells of a buildings.x3d. */
function roofs(file) {
  const heights = new Map();
  for (const shape of readBuildingsX3d(file).shapes.filter((s) => s.semantic === 'roof'))
    for (const [a, b, c] of shapeTriangles(shape)) {
      const key = [a, b, c].map((p) => `${Math.floor(p[0] / 2)},${Math.floor(p[1] / 2)}`)[0];
      heights.set(key, Math.max(heights.get(key) ?? 0, a[2], b[2], c[2]));
    }
  return heights;
}

test('a PALM static driver gives the four buildings of its run, in the run frame', { skip }, () => {
  const convert = (name, buildings) => {
    const out = path.join(folder, name);
    convertOk(out, '--var', `theta=${output.file}:theta`, '--buildings', buildings);
    return out;
  };
  const fromDriver = convert('driver', driver.file);
  const fromMask = convert('mask', 'mask');
  const dataset = readDatasetJson(fromDriver);
  assert.deepEqual(dataset.buildingsExtent, [0, 0, 0, 40, 40, 40]);
  assert.deepEqual(dataset.buildingsExtent, readDatasetJson(fromMask).buildingsExtent);
  const file = path.join(fromDriver, 'buildings.x3d');
  assert.deepEqual(
    [...readBuildingsX3d(file).heights.values()].sort((a, b) => a - b),
    [10, 20, 30, 40],
  );
  const driverRoofs = roofs(file);
  assert.deepEqual(
    [...new Set(driverRoofs.values())].sort((a, b) => a - b),
    [10, 20, 30, 40],
  );
  assert.deepEqual(driverRoofs, roofs(path.join(fromMask, 'buildings.x3d')));
});

test('the driver alone makes a buildings-only dataset at its origin', { skip: driver.skip }, () => {
  const out = path.join(folder, 'alone');
  convertOk(out, '--buildings', driver.file);
  const dataset = readDatasetJson(out);
  // origin_x, origin_y; z on the lowest terrain (zt = 4 m)
  assert.deepEqual(dataset.grid.origin, [3455249, 5424815, 4]);
  assert.deepEqual(dataset.buildingsExtent, [0, 0, 0, 40, 40, 40]);
});

test('buildings_3d overhangs: a bridge cell above open air is drawn with its underside', () => {
  // a 2 m tower at (0, 0) up to 8 m, and beside it a bridge cell from 6 to 8 m
  const [nx, ny, z] = [3, 2, [0, 1, 3, 5, 7]];
  const flags = new Array(z.length * ny * nx).fill(0);
  const at = (i, j, k) => i + nx * (j + ny * k);
  for (let k = 1; k <= 4; k++) flags[at(0, 0, k)] = 1;
  flags[at(1, 0, 4)] = 1;
  const float = (values) => axis(values, {}, 'float');
  const file = writeNetcdfFile(path.join(folder, 'bridge_static'), {
    axes: { x: float([1, 3, 5]), y: float([1, 3]), z: float(z) },
    variables: [{ name: 'buildings_3d', dimensions: ['z', 'y', 'x'], type: 'byte', data: flags }],
  });
  const out = path.join(folder, 'bridge');
  convertOk(out, '--buildings', file);
  const buildings = readBuildingsX3d(path.join(out, 'buildings.x3d'));
  assert.deepEqual(
    [...buildings.heights.values()].sort((a, b) => a - b),
    [8, 8],
  );
  // the bridge's underside: a floor at 6 m over x 2..4
  const floors = buildings.shapes
    .filter((shape) => shape.semantic === 'ground')
    .flatMap(shapeTriangles)
    .filter((triangle) => triangle.every((p) => Math.abs(p[2] - 6) < 1e-6));
  assert.ok(floors.length >= 2, 'the underside is drawn');
  assert.ok(floors.flat().every((p) => p[0] >= 2 - 1e-6 && p[0] <= 4 + 1e-6));
  // its far side, x = 4, is a wall from 6 to 8 m
  const farWall = buildings.shapes
    .filter((shape) => shape.semantic === 'wall')
    .flatMap(shapeTriangles)
    .filter((t) => t.every((p) => Math.abs(p[0] - 4) < 1e-6 && p[2] >= 6 - 1e-6));
  assert.ok(farWall.length >= 2, 'the bridge has its far wall');
});
