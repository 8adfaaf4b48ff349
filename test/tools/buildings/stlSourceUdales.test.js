// uDALES's own geometry: one connected surface, ground facets and buildings together (binary STL
// from MATLAB's stlwrite.m, as its example 101), not closed solids. --mask-buildings masks the
// cells under the buildings, on the whole domain and on one core's tile of a parallel run
// (fielddump.XXX.YYY.expnr.nc, whose coordinates place it in the domain the STL describes), and
// buildings.x3d holds the buildings, not one building that is the ground plane.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { convertOk } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { readBuildingsX3d, shapeTriangles } from '../../helpers/x3dBuildings.js';
import { insideBoxes } from '../../helpers/boxCells.js';
import { UDALES_CITY, writeUdalesCity } from '../../helpers/udalesRun.js';
import { readFrameCodes } from '../../../tools/io/datasetReader.js';
import { isStl, readStlTriangles } from '../../../tools/buildings/stlSource.js';

const folder = temporaryFolder();
const run = writeUdalesCity(path.join(folder, 'run'));

/** Converts a dump's θl and wind with the STL and --mask-buildings. */
function convertMasked(dump, name) {
  const out = path.join(folder, name);
  const vars = ['thl', 'u', 'v', 'w'].flatMap((n) => ['--var', `${n}=${dump}:${n}`]);
  const dataset = convertOk(
    out,
    ...vars,
    '--wind',
    'u,v,w',
    '--buildings',
    run.stl,
    '--mask-buildings',
  );
  return { out, dataset };
}

/**
 * Checks that the missing cells of θl are exactly those whose centres lie under a block, the
 * blocks placed in the grid's frame by its origin, and returns how many there are.
 */
function assertMaskedUnderBlocks(out, dataset, origin) {
  const [nx, ny, nz] = dataset.grid.dimensions;
  const boxes = UDALES_CITY.blocks.map(([x0, y0, x1, y1, h]) => [
    x0 - origin[0],
    y0 - origin[1],
    0,
    x1 - origin[0],
    y1 - origin[1],
    h,
  ]);
  const inside = insideBoxes(boxes, dataset.grid.spacing);
  const codes = readFrameCodes(out, dataset, 'thl', 0);
  let masked = 0;
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const missing = codes[i + nx * (j + ny * k)] === 0;
        assert.equal(missing, inside(i, j, k), `cell ${i},${j},${k}`);
        if (missing) masked++;
      }
  // the immersed boundary's 0 inside the buildings is gone from the range
  assert.ok(dataset.variables.thl.range[0] > 290, `${dataset.variables.thl.range}`);
  assert.equal(dataset.buildingsCoverMissing, true);
  return masked;
}

test('a uDALES STL: binary from stlwrite.m, one connected surface with its ground', () => {
  assert.ok(isStl(run.stl));
  const bytes = fs.readFileSync(run.stl);
  assert.match(bytes.subarray(0, 80).toString('latin1'), /^Created by stlwrite\.m \S+ \S+ +$/);
  const triangles = readStlTriangles(run.stl);
  // 12 × 10 lattice quads of ground and roofs, and the walls of three blocks
  assert.equal(triangles.length / 9, 2 * 12 * 10 + 2 * (8 + 14 + 6));
  const heights = new Set(triangles.filter((_, n) => n % 3 === 2));
  assert.deepEqual(
    [...heights].sort((a, b) => a - b),
    [0, 10, 16],
  );
});

test('--mask-buildings with a uDALES STL on the whole domain: the cells under its buildings', () => {
  const { out, dataset } = convertMasked(run.whole, 'whole');
  assert.deepEqual(dataset.grid.origin, [0, 0, 0]);
  // 4 × 4 columns 8 layers high, 8 × 6 columns 8 high, 4 × 2 columns 5 high
  assert.equal(assertMaskedUnderBlocks(out, dataset, [0, 0, 0]), 128 + 384 + 40);
  // the ground is no building: three blocks, as tall as they stand
  const buildings = readBuildingsX3d(path.join(out, 'buildings.x3d'));
  assert.deepEqual(
    [...buildings.heights.values()].sort((a, b) => a - b),
    [10, 16, 16],
  );
  const ground = buildings.shapes
    .flatMap(shapeTriangles)
    .filter((triangle) => triangle.every((point) => point[2] === 0));
  assert.deepEqual(ground, []);
});

test('--mask-buildings with a uDALES STL on one tile of a parallel run, placed by its coordinates', () => {
  const { out, dataset } = convertMasked(run.tile, 'tile');
  assert.deepEqual(dataset.grid.origin, run.tileOrigin);
  assert.deepEqual(dataset.grid.dimensions, [...UDALES_CITY.tile, UDALES_CITY.dimensions[2]]);
  // the tile holds 6 × 4 columns of the second block (8 layers) and all of the third (4 × 2, 5)
  assert.equal(assertMaskedUnderBlocks(out, dataset, run.tileOrigin), 6 * 4 * 8 + 40);
  // the blocks on the tile, in its frame: the third's roof at x 12…20, y 12…16 from its corner
  const buildings = readBuildingsX3d(path.join(out, 'buildings.x3d'));
  assert.deepEqual(
    [...buildings.heights.values()].sort((a, b) => a - b),
    [10, 16],
  );
  const roof = buildings.shapes
    .flatMap(shapeTriangles)
    .flat()
    .filter((point) => point[2] === 10);
  assert.ok(roof.length > 0);
  for (const [x, y] of roof) assert.ok(x >= 12 && x <= 20 && y >= 12 && y <= 16, `${x},${y}`);
});
