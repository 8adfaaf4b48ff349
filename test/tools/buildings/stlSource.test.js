// STL buildings (ASCII and binary) in the grid frame, as uDALES writes its geometry, and
// --mask-buildings for an immersed-boundary run that stores numbers inside them: the cells whose
// centres lie inside the closed surfaces become missing, so ranges and the picture leave them out.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { readBuildingsX3d } from '../../helpers/x3dBuildings.js';
import { isStl, readStlTriangles } from '../../../tools/buildings/stlSource.js';
import { asciiStl, binaryStl, boxTriangles } from '../../helpers/stlWriter.js';
import { convertMasked, writeImmersedRun, wronglyMasked } from '../../helpers/immersedRun.js';

const folder = temporaryFolder();
const grid = { dimensions: [16, 12, 8], spacing: [2, 2, 2] };
// two boxes in metres: [x0, y0, z0, x1, y1, z1]
const BOXES = [
  [4, 4, 0, 12, 10, 10],
  [18, 14, 0, 26, 22, 6],
];

const writeAsciiStl = (file, triangles) => fs.writeFileSync(file, asciiStl(triangles));
const writeBinaryStl = (file, triangles) => fs.writeFileSync(file, binaryStl(triangles));

test('STL, ASCII and binary, gives the same triangles', () => {
  const triangles = BOXES.flatMap(boxTriangles);
  writeAsciiStl(path.join(folder, 'a.stl'), triangles);
  writeBinaryStl(path.join(folder, 'b.stl'), triangles);
  assert.ok(isStl(path.join(folder, 'a.stl')) && isStl(path.join(folder, 'b.stl')));
  assert.deepEqual(
    readStlTriangles(path.join(folder, 'a.stl')),
    readStlTriangles(path.join(folder, 'b.stl')),
  );
  fs.writeFileSync(path.join(folder, 'c.stl'), 'solid nothing\nfacet normal 0 0 1\n');
  assert.throws(() => readStlTriangles(path.join(folder, 'c.stl')), /c\.stl: not an STL file/);
});

test('--mask-buildings: an immersed-boundary run with STL buildings', () => {
  // a uDALES-like run: numbers inside the buildings (the immersed boundary's own), never missing
  const run = writeImmersedRun(folder, grid, BOXES, (i, j, k) => 300 + 0.1 * i + 0.05 * k);
  for (const [kind, write] of [
    ['ascii', writeAsciiStl],
    ['binary', writeBinaryStl],
  ]) {
    const stl = path.join(folder, `${kind}.stl`);
    write(stl, BOXES.flatMap(boxTriangles));
    const out = path.join(folder, `masked-${kind}`);
    const { dataset, codes } = convertMasked(out, run.glob, stl);
    // the 250 K inside the buildings is gone from the range
    assert.ok(
      dataset.variables.temperature.range[0] >= 300,
      `${dataset.variables.temperature.range}`,
    );
    assert.equal(dataset.buildingsCoverMissing, true);
    const wrong = wronglyMasked(codes, grid.dimensions, run.inside);
    assert.deepEqual(
      wrong.slice(0, 10),
      [],
      `${wrong.length} cells masked wrongly (the first ten)`,
    );
    const buildings = readBuildingsX3d(path.join(out, 'buildings.x3d'));
    assert.deepEqual(
      [...buildings.heights.values()].sort((a, b) => a - b),
      [6, 10],
    );
  }
});

test('--mask-buildings needs a volume and buildings from a file', () => {
  const { code, stderr } = runTool('tools/convert.js', [
    '--out',
    path.join(folder, 'x'),
    '--mask-buildings',
  ]);
  assert.equal(code, 1);
  assert.match(
    stderr,
    /^error: --mask-buildings: give the volume \(--var\) and its buildings from a file/,
  );
});
