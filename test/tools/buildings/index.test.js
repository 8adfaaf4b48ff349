// The building-source registry: every source answers the interface index.js documents, sources
// are tried in their order (the word "mask", a PALM static driver and STL by their contents, then
// names), and a file no source takes is refused with what each would take.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { detectBuildingSource, SOURCES } from '../../../tools/buildings/index.js';
import { asciiStl, binaryStl, boxTriangles } from '../../helpers/stlWriter.js';
import { writeNetcdf3 } from '../../helpers/netcdf3Writer.js';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';

const folder = temporaryFolder();
const box = boxTriangles([0, 0, 0, 4, 4, 9]);
const detected = async (file) => (await detectBuildingSource(file))?.name ?? null;

test('every building source exports the registry interface, under a name of its own', () => {
  for (const source of SOURCES) {
    assert.equal(typeof source.name, 'string');
    assert.equal(typeof source.describes, 'string', `${source.name}.describes`);
    for (const key of ['detect', 'open'])
      assert.equal(typeof source[key], 'function', `${source.name}.${key}`);
  }
  assert.equal(new Set(SOURCES.map((source) => source.name)).size, SOURCES.length);
});

test('detection: the word, then contents (PALM static driver, STL), then names', async () => {
  const write = (name, bytes) => {
    const file = path.join(folder, name);
    fs.writeFileSync(file, bytes);
    return file;
  };
  const driver = writeNetcdf3({
    dimensions: { x: 2, y: 2 },
    variables: [
      { name: 'x', dimensions: ['x'], type: 'float', data: [1, 3] },
      { name: 'y', dimensions: ['y'], type: 'float', data: [1, 3] },
      { name: 'buildings_2d', dimensions: ['y', 'x'], type: 'float', data: [0, 5, 0, 0] },
    ],
  });
  assert.equal(await detected('mask'), 'mask');
  // contents before names: a driver or an STL under any name
  assert.equal(await detected(write('driver.json', driver)), 'palm-static');
  assert.equal(await detected(write('ascii.gml', asciiStl(box))), 'stl');
  assert.equal(await detected(write('binary.dat', binaryStl(box))), 'stl');
  // names, for files that need not exist (their sources say what is missing)
  assert.equal(await detected(path.join(folder, 'none.SHP')), 'shapefile');
  for (const name of ['a.gml', 'a.citygml', 'a.xml'])
    assert.equal(await detected(path.join(folder, name)), 'citygml');
  for (const name of ['a.json', 'a.jsonl'])
    assert.equal(await detected(path.join(folder, name)), 'cityjson');
  assert.equal(await detected(write('mesh.obj', 'v 0 0 0\n')), null);
  // a folder is no STL, whatever its name
  fs.mkdirSync(path.join(folder, 'tiles.json'));
  assert.equal(await detected(path.join(folder, 'tiles.json')), 'cityjson');
});

test('a file no source takes is refused, naming what each source takes', () => {
  const file = path.join(folder, 'mesh.obj');
  fs.writeFileSync(file, 'v 0 0 0\n');
  const result = runTool('tools/convert.js', [
    '--quiet',
    '--out',
    path.join(folder, 'obj'),
    '--buildings',
    file,
  ]);
  assert.equal(result.code, 1);
  assert.match(result.stderr, /^error: --buildings .*mesh\.obj: unknown format; give "mask"/);
  for (const source of SOURCES) assert.ok(result.stderr.includes(source.describes), source.name);
});
