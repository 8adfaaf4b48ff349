// Damaged building files end in a clear error naming the file and the object, never a stack
// trace; ids with control characters keep buildings.x3d valid XML; footprints that are NaN or
// have no area are said to be so (not "none lies on the grid").
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { SaxesParser } from 'saxes';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { writePolygonShapefile } from '../../../tools/fixtures/shapefileWriter.js';

const folder = temporaryFolder();
let counter = 0;

/** A CityJSON 1.1 document of one 10 m cube, building id `id`, changed by `change`. */
function cityJson(change = () => {}, id = 'b1') {
  const document = {
    type: 'CityJSON',
    version: '1.1',
    transform: { scale: [0.01, 0.01, 0.01], translate: [0, 0, 0] },
    vertices: [
      [0, 0, 0],
      [1000, 0, 0],
      [1000, 1000, 0],
      [0, 1000, 0],
      [0, 0, 1000],
      [1000, 0, 1000],
      [1000, 1000, 1000],
      [0, 1000, 1000],
    ],
    CityObjects: {
      [id]: {
        type: 'Building',
        geometry: [
          {
            type: 'Solid',
            lod: '1',
            boundaries: [
              [
                [[0, 3, 2, 1]],
                [[4, 5, 6, 7]],
                [[0, 1, 5, 4]],
                [[1, 2, 6, 5]],
                [[2, 3, 7, 6]],
                [[3, 0, 4, 7]],
              ],
            ],
          },
        ],
      },
    },
  };
  change(document, document.CityObjects[id].geometry[0]);
  const file = path.join(folder, `city${counter++}.json`);
  fs.writeFileSync(file, JSON.stringify(document));
  return file;
}

function convert(file) {
  const out = path.join(folder, `out${counter++}`);
  return { out, ...runTool('tools/convert.js', ['--out', out, '--buildings', file, '--quiet']) };
}

function assertRefused(result, pattern) {
  assert.equal(result.code, 1, result.stderr);
  assert.match(result.stderr, /^error: /);
  assert.match(result.stderr, pattern);
  assert.doesNotMatch(result.stderr, /\n\s+at /);
  assert.equal(fs.existsSync(result.out), false);
  const partial = fs
    .readdirSync(folder)
    .filter((name) => name.startsWith(`.${path.basename(result.out)}.`));
  assert.deepEqual(partial, []);
}

test('CityJSON vertex indices out of range, negative or fractional name the file and object', () => {
  for (const index of [8, -1, 1.5, '2', null]) {
    const file = cityJson((document, geometry) => {
      geometry.boundaries[0][1][0][2] = index;
    });
    assertRefused(
      convert(file),
      new RegExp(
        `^error: ${file.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}: CityObject "b1": vertex index ${JSON.stringify(index).replace(/[.*+?^${}()|[\]\\]/g, '\\$&')} is not one of the 8 vertices`,
      ),
    );
  }
});

test('a bad CityJSON transform, vertex or boundaries are refused, naming what is wrong', () => {
  const cases = [
    [
      (d) => (d.transform = { scale: [1, 1], translate: [0, 0, 0] }),
      /"transform" is .*three numbers each/,
    ],
    [(d) => (d.transform = { scale: 'big' }), /"transform" is/],
    [
      (d) => (d.vertices[3] = [0, 'y', 0]),
      /vertex 3 is \[0,"y",0\]; every vertex must be three numbers/,
    ],
    [(d) => (d.vertices[2] = [Infinity, 0, 0]), /vertex 2 is \[null,0,0\]/],
    [(d, g) => (g.boundaries = null), /CityObject "b1": a Solid "boundaries" is null, not a list/],
    [(d, g) => (g.boundaries[0][2] = null), /CityObject "b1": a Solid surface is null, not a list/],
    [(d, g) => (g.boundaries[0] = 7), /CityObject "b1": a Solid shell is 7, not a list/],
    [(d) => (d.CityObjects = 'x'), /"CityObjects" is not an object/],
  ];
  for (const [change, pattern] of cases) assertRefused(convert(cityJson(change)), pattern);
});

test('ids with control characters are shown as control pictures: buildings.x3d stays XML', () => {
  const file = cityJson(() => {}, 'a\u0001b\u001b[31m<&\'"\\\ud800z');
  const result = convert(file);
  assert.equal(result.code, 0, result.stderr);
  const x3d = fs.readFileSync(path.join(result.out, 'buildings.x3d'), 'utf8');
  const parser = new SaxesParser();
  let error = null;
  parser.on('error', (e) => (error ??= e));
  parser.write(x3d).close();
  assert.equal(error, null);
  assert.match(x3d, /value='"a␁b␛\[31m&#60;&#38;&#39;\ufffdz"'/);
});

test('footprints that are NaN or have no area are said to be so', () => {
  const fields = [
    { name: 'id', type: 'N', length: 4 },
    { name: 'height', type: 'N', length: 4 },
  ];
  const nan = path.join(folder, 'nan');
  writePolygonShapefile(
    nan,
    [
      {
        rings: [
          [
            [0, 0],
            [NaN, 0],
            [10, 10],
            [0, 10],
          ],
        ],
        properties: { id: 1, height: 9 },
      },
    ],
    fields,
  );
  assertRefused(
    convert(`${nan}.shp`),
    /nan\.shp: no building to convert: 1 have coordinates that are not finite numbers/,
  );
  const flat = path.join(folder, 'flat');
  writePolygonShapefile(
    flat,
    [
      {
        rings: [
          [
            [0, 0],
            [5, 5],
            [10, 10],
            [5, 5.000000001],
          ],
        ],
        properties: { id: 1, height: 9 },
      },
    ],
    fields,
  );
  const result = convert(`${flat}.shp`);
  assertRefused(
    result,
    /flat\.shp: no building to convert: 1 are degenerate: no polygon with an area/,
  );
  assert.doesNotMatch(result.stderr, /lies on the grid/);
});

test('a CityJSON file with a UTF-8 byte order mark converts', () => {
  const file = cityJson();
  fs.writeFileSync(file, `\ufeff${fs.readFileSync(file, 'utf8')}`);
  const result = convert(file);
  assert.equal(result.code, 0, result.stderr);
});

test('broken JSON is quoted on one line, a .dbf shorter than its .shp is named', () => {
  const file = path.join(folder, 'broken.json');
  fs.writeFileSync(file, '{"type": "CityJSON",\n\t\t"version": "1.1", "vertices": [\n\tJ3]}');
  const broken = convert(file);
  assertRefused(broken, /broken\.json: not valid JSON \(.*\\x0a/);
  assert.equal(broken.stderr.trimEnd().split('\n').length, 1);
  const base = path.join(folder, 'short');
  const square = (x) => [
    [x, 0],
    [x + 5, 0],
    [x + 5, 5],
    [x, 5],
  ];
  writePolygonShapefile(
    base,
    [1, 2, 3].map((n) => ({ rings: [square(10 * n)], properties: { id: n, height: 9 } })),
    [
      { name: 'id', type: 'N', length: 4 },
      { name: 'height', type: 'N', length: 4 },
    ],
  );
  const dbf = fs.readFileSync(`${base}.dbf`);
  fs.writeFileSync(`${base}.dbf`, dbf.subarray(0, dbf.length - 10));
  assertRefused(convert(`${base}.shp`), /short\.dbf: record 3 has no attributes/);
});
