// `npm run convert -- --buildings …` end to end: real cities from ../shared/data (skipped, saying
// why, when absent), edge-case corpora, hostile XML, and how buildings join a dataset.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { sharedData } from '../../helpers/sharedData.js';
import { readBuildingsX3d, shapeTriangles } from '../../helpers/x3dBuildings.js';
import { readDatasetJson } from '../../../tools/io/datasetReader.js';
import { writePolygonShapefile } from '../../../tools/fixtures/shapefileWriter.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { insideRing } from '../../../tools/buildings/geometry/buildingGeometry.js';

const folder = temporaryFolder();
const convert = (...args) => runTool('tools/convert.js', args);
let counter = 0;
const fresh = (name) => path.join(folder, `${name}-${counter++}`);

function convertOk(...args) {
  const result = convert(...args);
  assert.equal(result.code, 0, result.stderr);
  return result;
}

function convertFails(message, ...args) {
  const out = args[args.indexOf('--out') + 1];
  const result = convert(...args);
  assert.equal(result.code, 1, result.stdout);
  assert.match(result.stderr, /^error: /);
  assert.match(result.stderr, message);
  assert.equal(fs.existsSync(out), false, 'nothing written');
  assert.deepEqual(
    fs.readdirSync(path.dirname(out)).filter((name) => name.includes('.partial')),
    [],
  );
  return result;
}

/** The converter refusing `file` as buildings (--out a fresh folder named `name`, then `flags`). */
const buildingsRefused = (message, name, file, ...flags) =>
  convertFails(message, '--out', fresh(name), '--buildings', file, ...flags);

const manhattan = sharedData('shapefile/nyc_lower_manhattan/buildings.shp');
test(
  'Lower Manhattan: feet become metres, WGS 84 becomes UTM 18N, the tallest is about 525 m',
  { skip: manhattan.skip },
  () => {
    const out = fresh('manhattan');
    const { stdout, stderr } = convertOk(
      '--out',
      out,
      '--buildings',
      manhattan.file,
      '--height-unit',
      'ft',
    );
    assert.match(stdout, /height from field "height", feet converted to metres/);
    assert.match(stdout, /reprojected from EPSG:4326 to EPSG:32618/);
    const dataset = readDatasetJson(out);
    assert.equal(dataset.grid.crs, 'EPSG:32618');
    assert.equal(dataset.buildings, 'buildings.x3d');
    const { ids, heights, shapes } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
    const tallest = Math.max(...heights.values());
    assert.ok(Math.abs(tallest - 1722 * 0.3048) < 0.01, `tallest ${tallest}`);
    const skipped = Number(
      /skipped (\d+) records without a positive "height"/.exec(stderr)?.[1] ?? 0,
    );
    assert.equal(ids.size + skipped, 646);
    assert.ok(shapes.length < 40, `${shapes.length} shapes for ${ids.size} buildings`);
    // metres: the district is about 1.7 km across
    const [x0, y0, , x1, y1] = dataset.buildingsExtent;
    assert.ok(
      x1 - x0 > 1400 && x1 - x0 < 2000 && y1 - y0 > 1800 && y1 - y0 < 2500,
      `${x1 - x0} × ${y1 - y0}`,
    );
  },
);

const corpus = (name) => sharedData(`shapefile/corpus_mbostock/${name}`);
test(
  'the shapefile edge-case corpora get clear messages',
  { skip: corpus('polygons.shp').skip },
  async (t) => {
    for (const [what, message, name, file, ...flags] of [
      [
        'no height field: the fields are listed',
        /no height field found; use --height-field NAME \(fields: FID\)/,
        'polygons',
        'polygons.shp',
      ],
      [
        'an unknown --height-field lists the fields',
        /no field "tall" for --height-field; fields: FID/,
        'polygons',
        'polygons.shp',
        '--height-field',
        'tall',
      ],
      [
        'a text field is not a height',
        /field "name" holds text, not numbers/,
        'latin1',
        'latin1-property.shp',
        '--height-field',
        'name',
      ],
      [
        'points are skipped and counted',
        /no buildings to convert \(skipped: \d+ Point shapes \(not polygons\)\)/,
        'points',
        'points.shp',
        '--height-field',
        'FID',
      ],
      [
        'an empty shapefile has no fields and no buildings',
        /empty\.dbf: no field "FID" for --height-field; fields: none/,
        'empty',
        'empty.shp',
        '--height-field',
        'FID',
      ],
      ['a missing .dbf is named', /no \.dbf beside it/, 'nodbf', 'pointm.shp'],
    ])
      await t.test(what, () => buildingsRefused(message, name, corpus(file).file, ...flags));
    const latin1 = sharedData('shapefile/corpus_pyshp/latin1.shp');
    await t.test('a missing .shx is named, with the fix', { skip: latin1.skip }, () => {
      buildingsRefused(
        /no \.shx beside it; the shapefile is incomplete: restore the \.shx/,
        'noshx',
        latin1.file,
      );
    });
    const blockgroups = sharedData('shapefile/corpus_pyshp/blockgroups.shp');
    await t.test(
      'real census multi-polygons with holes convert with a chosen field and --crs',
      { skip: blockgroups.skip },
      () => {
        const out = fresh('blockgroups');
        convertOk(
          '--out',
          out,
          '--buildings',
          blockgroups.file,
          '--height-field',
          'HOUSEHOLDS',
          '--storey-height',
          '3',
          '--crs',
          'EPSG:4326',
        );
        const { ids } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
        assert.ok(ids.size > 600 && ids.size <= 663, `${ids.size}`);
        assert.equal(readDatasetJson(out).grid.crs, 'EPSG:32610');
      },
    );
  },
);

test('DBF text decodes by the .cpg, else as latin-1', () => {
  const base = path.join(folder, 'encoding');
  writePolygonShapefile(
    base,
    [
      {
        rings: [
          [
            [0, 0],
            [10, 0],
            [10, 10],
            [0, 10],
          ],
        ],
        properties: { id: 'Käthe-Kollwitz-Straße', height: 9 },
      },
    ],
    [
      { name: 'id', type: 'C', length: 30 },
      { name: 'height', type: 'N', length: 5 },
    ],
  );
  const utf8 = fresh('utf8');
  convertOk('--out', utf8, '--buildings', `${base}.shp`);
  assert.deepEqual(
    [...readBuildingsX3d(path.join(utf8, 'buildings.x3d')).ids],
    ['Käthe-Kollwitz-Straße'],
  );
  // the same table in latin-1 with no .cpg
  const dbf = fs.readFileSync(`${base}.dbf`);
  const at = dbf.indexOf(Buffer.from('Käthe-Kollwitz-Straße'));
  const latin = Buffer.concat([
    dbf.subarray(0, at),
    Buffer.from('Käthe-Kollwitz-Straße'.padEnd(30), 'latin1'),
    dbf.subarray(at + 30),
  ]);
  fs.writeFileSync(`${base}.dbf`, latin);
  fs.rmSync(`${base}.cpg`);
  const latin1 = fresh('latin1');
  convertOk('--out', latin1, '--buildings', `${base}.shp`);
  assert.deepEqual(
    [...readBuildingsX3d(path.join(latin1, 'buildings.x3d')).ids],
    ['Käthe-Kollwitz-Straße'],
  );
});

const berlin = sharedData('citygml/Berlin_Moabit_1Bldg_v2.gml');
test(
  'CityGML 2.0 LoD2: one Berlin building with roof, wall and ground surfaces, in EPSG:25833',
  { skip: berlin.skip },
  () => {
    const out = fresh('berlin');
    convertOk('--out', out, '--buildings', berlin.file);
    const dataset = readDatasetJson(out);
    assert.equal(dataset.grid.crs, 'EPSG:25833');
    const { ids, shapes } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
    assert.equal(ids.size, 1);
    assert.deepEqual(shapes.map((shape) => shape.semantic).sort(), ['ground', 'roof', 'wall']);
    for (const triangle of shapeTriangles(shapes.find((shape) => shape.semantic === 'roof'))) {
      const [a, b, c] = triangle;
      const nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      assert.ok(nz >= 0, 'roofs face up');
    }
  },
);

const houses = sharedData('citygml/citygml4j_LOD2_Buildings_v100.gml');
test(
  'CityGML 1.0 in ISO-8859-1: the 100 citygml4j houses, with their measuredHeight',
  { skip: houses.skip },
  () => {
    const out = fresh('houses');
    convertOk('--out', out, '--buildings', houses.file);
    const { ids, heights } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
    assert.equal(ids.size, 100);
    assert.ok([...heights.values()].every((h) => h > 0));
    assert.equal(readDatasetJson(out).grid.crs, null, 'local coordinates');
  },
);

const delftGml = sharedData('citygml/delft_3dfier_lod1_topocity.gml');
test(
  'CityGML LoD1 solids: 10 Delft buildings, each a closed solid (not doubled by its LoD0 footprint)',
  { skip: delftGml.skip },
  () => {
    const out = fresh('delft-gml');
    convertOk('--out', out, '--buildings', delftGml.file);
    assert.equal(readDatasetJson(out).grid.crs, 'EPSG:28992', 'the horizontal part of EPSG:7415');
    const { ids, shapes } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
    assert.equal(ids.size, 10);
    const triangles = shapes.flatMap(shapeTriangles);
    const volume = triangles.reduce(
      (sum, [a, b, c]) =>
        sum +
        (a[0] * (b[1] * c[2] - b[2] * c[1]) -
          a[1] * (b[0] * c[2] - b[2] * c[0]) +
          a[2] * (b[0] * c[1] - b[1] * c[0])) /
          6,
      0,
    );
    assert.ok(volume > 0, 'outward as a whole');
  },
);

test('CityGML 3.0 with con: surfaces and gml:pos converts', () => {
  const file = path.join(folder, 'city3.gml');
  // a ring's points as "x y z" positions, comma-separated
  const ring = (points) =>
    `<gml:LinearRing>${points
      .split(', ')
      .map((p) => `<gml:pos>${p}</gml:pos>`)
      .join('')}</gml:LinearRing>`;
  const surface = (kind, points) =>
    `<bldg:boundary><con:${kind}><core:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember><gml:Polygon><gml:exterior>${ring(points)}</gml:exterior></gml:Polygon></gml:surfaceMember></gml:MultiSurface></core:lod2MultiSurface></con:${kind}></bldg:boundary>`;
  fs.writeFileSync(
    file,
    `<?xml version="1.0" encoding="UTF-8"?>
<core:CityModel xmlns:core="http://www.opengis.net/citygml/3.0" xmlns:bldg="http://www.opengis.net/citygml/building/3.0" xmlns:con="http://www.opengis.net/citygml/construction/3.0" xmlns:gml="http://www.opengis.net/gml/3.2">
<core:cityObjectMember><bldg:Building gml:id="b3">
${surface('RoofSurface', '0 0 6, 5 0 6, 5 5 6, 0 5 6, 0 0 6')}
${surface('WallSurface', '0 0 0, 5 0 0, 5 0 6, 0 0 6, 0 0 0')}
${surface('GroundSurface', '0 0 0, 0 5 0, 5 5 0, 5 0 0, 0 0 0')}
</bldg:Building></core:cityObjectMember></core:CityModel>`,
  );
  const out = fresh('city3');
  convertOk('--out', out, '--buildings', file);
  const { ids, shapes } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
  assert.deepEqual([...ids], ['b3']);
  assert.deepEqual(shapes.map((shape) => shape.semantic).sort(), ['ground', 'roof', 'wall']);
  // a file's faces may be wound either way: drawn from both sides
  assert.ok(shapes.every((shape) => !shape.solid));
});

/** Whether every triangle of the shapes faces out of the solid `inside(point)` describes. */
function facesOutward(shapes, inside) {
  for (const triangle of shapes.flatMap(shapeTriangles)) {
    const [a, b, c] = triangle;
    const u = [0, 1, 2].map((axis) => b[axis] - a[axis]);
    const v = [0, 1, 2].map((axis) => c[axis] - a[axis]);
    const normal = [
      u[1] * v[2] - u[2] * v[1],
      u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0],
    ];
    const length = Math.hypot(...normal);
    const centre = [0, 1, 2].map((axis) => (a[axis] + b[axis] + c[axis]) / 3);
    const offset = (sign) =>
      centre.map((value, axis) => value + (sign * 0.01 * normal[axis]) / length);
    if (inside(offset(1)) || !inside(offset(-1))) return false;
  }
  return true;
}

test('generated buildings are solid, every face outward: footprints with courtyards, mask blocks', () => {
  const out = fresh('outward');
  const base = path.join(folder, 'outward-footprints');
  // an L with a courtyard, its outline given clockwise (the shapefile convention), and a square
  const outline = [
    [0, 0],
    [0, 30],
    [10, 30],
    [10, 10],
    [30, 10],
    [30, 0],
  ];
  const courtyard = [
    [3, 3],
    [7, 3],
    [7, 7],
    [3, 7],
  ];
  writePolygonShapefile(
    base,
    [{ rings: [outline, courtyard], properties: { id: 'L', height: 9 } }],
    [
      { name: 'id', type: 'C', length: 4 },
      { name: 'height', type: 'N', length: 5 },
    ],
  );
  convertOk('--out', out, '--buildings', `${base}.shp`);
  const footprints = readBuildingsX3d(path.join(out, 'buildings.x3d')).shapes;
  assert.ok(footprints.length > 0 && footprints.every((shape) => shape.solid));
  const inL = ([x, y, z]) =>
    z > 0 && z < 9 && insideRing(outline, x, y) && !insideRing(courtyard, x, y);
  assert.ok(facesOutward(footprints, inL), 'extruded footprint');
  assert.equal(readDatasetJson(out).buildingsCoverMissing, undefined, 'no volume to hide');

  const masked = fresh('outward-mask');
  convertOk('--out', masked, '--var', `temperature=${smallVolume()}`, '--buildings', 'mask');
  const blocks = readBuildingsX3d(path.join(masked, 'buildings.x3d')).shapes;
  assert.ok(blocks.every((shape) => shape.solid));
  const inTower = ([x, y, z]) => x > 8 && x < 20 && y > 8 && y < 20 && z > 0 && z < 12;
  assert.ok(facesOutward(blocks, inTower), 'mask block');
});

test('hostile or empty XML fails safely, naming the file and line', async (t) => {
  for (const [what, name, text, message] of [
    [
      'an XML bomb',
      'bomb',
      `<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;"><!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">]>\n<CityModel>&lol3;</CityModel>`,
      /bomb\.gml:\d+: the DTD declares entities; Canyon never expands them/,
    ],
    [
      'an external entity',
      'xxe',
      `<?xml version="1.0"?>\n<!DOCTYPE foo [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>\n<CityModel><gml:name>&xxe;</gml:name></CityModel>`,
      /xxe\.gml:\d+: the DTD declares entities/,
    ],
    [
      'an undeclared entity',
      'undeclared',
      `<?xml version="1.0"?>\n<CityModel>&xxe;</CityModel>`,
      /undeclared\.gml:2: not well-formed XML/,
    ],
    [
      'a CityGML file with no buildings',
      'nothing',
      `<?xml version="1.0"?>\n<CityModel xmlns="http://www.opengis.net/citygml/2.0"><cityObjectMember><Road/></cityObjectMember></CityModel>`,
      /nothing\.gml: no bldg:Building elements in this CityGML 2\.0 file/,
    ],
  ])
    await t.test(what, () => {
      const file = path.join(folder, `${name}.gml`);
      fs.writeFileSync(file, text);
      buildingsRefused(message, name, file);
    });
});

const zurich = sharedData('cityjson/zurich_subset_lod2.json');
test(
  'CityJSON 1.1: Zürich LoD2, 49 buildings with 161 parts, quantised vertices, EPSG:2056',
  { skip: zurich.skip },
  () => {
    const out = fresh('zurich');
    const { stdout } = convertOk('--out', out, '--buildings', zurich.file);
    assert.match(stdout, /49 buildings \(161 parts\)/);
    const dataset = readDatasetJson(out);
    assert.equal(dataset.grid.crs, 'EPSG:2056');
    assert.ok(
      dataset.grid.origin[0] > 2600000 && dataset.grid.origin[1] > 1200000,
      'real LV95 coordinates',
    );
  },
);

test(
  'CityJSON Text Sequences stream feature by feature and give the same buildings',
  { skip: zurich.skip },
  () => {
    const document = JSON.parse(fs.readFileSync(zurich.file, 'utf8'));
    const lines = [
      JSON.stringify({
        type: 'CityJSON',
        version: document.version,
        transform: document.transform,
        metadata: document.metadata,
        CityObjects: {},
        vertices: [],
      }),
    ];
    for (const [id, object] of Object.entries(document.CityObjects)) {
      if (object.type !== 'Building') continue;
      const members = [id, ...(object.children ?? [])];
      const used = new Map();
      const remap = (b) =>
        typeof b === 'number'
          ? used.has(b)
            ? used.get(b)
            : (used.set(b, used.size), used.size - 1)
          : b.map(remap);
      const objects = {};
      for (const member of members) {
        const o = document.CityObjects[member];
        objects[member] = {
          ...o,
          geometry: (o.geometry ?? []).map((g) => ({ ...g, boundaries: remap(g.boundaries) })),
        };
      }
      const vertices = [...used.keys()].map((v) => document.vertices[v]);
      lines.push(JSON.stringify({ type: 'CityJSONFeature', id, CityObjects: objects, vertices }));
    }
    const file = path.join(folder, 'zurich.city.jsonl');
    fs.writeFileSync(file, `${lines.join('\n')}\n`);
    const [a, b] = [fresh('zurich-json'), fresh('zurich-jsonl')];
    convertOk('--out', a, '--buildings', zurich.file);
    convertOk('--out', b, '--buildings', file);
    const [x, y] = [a, b].map((out) => readBuildingsX3d(path.join(out, 'buildings.x3d')));
    assert.deepEqual([...y.ids].sort(), [...x.ids].sort());
    assert.deepEqual(readDatasetJson(b).buildingsExtent, readDatasetJson(a).buildingsExtent);
  },
);

const multiLod = sharedData('cityjson/multi_lod.json');
test('CityJSON 2.0 with several LoDs takes the one closest to 2', { skip: multiLod.skip }, () => {
  const out = fresh('multilod');
  convertOk('--out', out, '--buildings', multiLod.file);
  const { ids, shapes } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
  assert.equal(ids.size, 10);
  // LoD 2.2 has sloped roofs: some roof normals are not vertical
  const sloped = shapes
    .filter((shape) => shape.semantic === 'roof')
    .some((shape) => shape.normals.some((value, n) => n % 3 === 2 && value < 0.99));
  assert.ok(sloped, 'sloped roofs of LoD 2.2');
});

const delftJson = sharedData('cityjson/delft.json');
test(
  'CityJSON 2.0 Delft: the 160 buildings among other city objects',
  { skip: delftJson.skip },
  () => {
    const out = fresh('delft-json');
    convertOk('--out', out, '--buildings', delftJson.file);
    assert.equal(readBuildingsX3d(path.join(out, 'buildings.x3d')).ids.size, 160);
  },
);

test('an unknown CityJSON version is refused', () => {
  const file = path.join(folder, 'old.json');
  fs.writeFileSync(
    file,
    JSON.stringify({ type: 'CityJSON', version: '0.9', CityObjects: {}, vertices: [] }),
  );
  buildingsRefused(
    /CityJSON version "0\.9" is not one Canyon reads \(1\.0, 1\.1, 2\.0\); upgrade it with cjio/,
    'old',
    file,
  );
});

/** A 20 × 20 × 5 volume with a 3 × 3 × 3 tower of missing voxels; `floating` adds one aloft. */
function smallVolume({ floating = false } = {}) {
  const run = path.join(folder, `volume-${counter++}`);
  fs.mkdirSync(run);
  const values = new Float32Array(20 * 20 * 5).map((_, n) => {
    const i = n % 20;
    const j = Math.floor(n / 20) % 20;
    const k = Math.floor(n / 400);
    if (floating && i === 10 && j === 10 && k === 4) return NaN;
    return i >= 2 && i < 5 && j >= 2 && j < 5 && k < 3 ? NaN : 300 + k;
  });
  writeEulagDump(path.join(run, 'T_0.txt'), values, {
    dimensions: [20, 20, 5],
    spacing: [4, 4, 4],
  });
  return path.join(run, 'T_*.txt');
}

/** smallVolume's arguments as a georeferenced grid: 4 m cells from (440000, 4474000) in UTM 30N. */
const georeferencedVolume = (options) => [
  '--var',
  `temperature=${smallVolume(options)}`,
  '--crs',
  'EPSG:25830',
  '--origin',
  '440000,4474000,0',
  '--quiet',
];

test('buildings join an existing dataset in its frame; those outside the grid are counted', () => {
  const out = fresh('joined');
  convertOk('--out', out, ...georeferencedVolume());
  const before = readDatasetJson(out);
  const base = path.join(folder, 'joined-footprints');
  const square = (x, y, s) => [
    [x, y],
    [x + s, y],
    [x + s, y + s],
    [x, y + s],
  ];
  writePolygonShapefile(
    base,
    [
      { rings: [square(440008, 4474008, 12)], properties: { id: 'inside', height: 12 } },
      { rings: [square(450000, 4474000, 10)], properties: { id: 'far away', height: 10 } },
    ],
    [
      { name: 'id', type: 'C', length: 12 },
      { name: 'height', type: 'N', length: 5 },
    ],
    'PROJCS["ETRS_1989_UTM_Zone_30N",GEOGCS["GCS_ETRS_1989",DATUM["D_ETRS_1989",SPHEROID["GRS_1980",6378137.0,298.257222101]],PRIMEM["Greenwich",0.0],UNIT["Degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],PARAMETER["False_Easting",500000.0],PARAMETER["False_Northing",0.0],PARAMETER["Central_Meridian",-3.0],PARAMETER["Scale_Factor",0.9996],PARAMETER["Latitude_Of_Origin",0.0],UNIT["Meter",1.0]]',
  );
  const { stderr } = convertOk('--out', out, '--buildings', `${base}.shp`);
  assert.match(stderr, /1 building\(s\) lie outside the grid and were left out/);
  const after = readDatasetJson(out);
  assert.deepEqual(after.variables, before.variables);
  assert.equal(after.buildings, 'buildings.x3d');
  // the footprint at 8..20 m from the origin, in the grid frame, no Transform needed
  assert.deepEqual(after.buildingsExtent, [8, 8, 0, 20, 20, 12]);
  assert.deepEqual([...readBuildingsX3d(path.join(out, 'buildings.x3d')).ids], ['inside']);
  // the footprint's cells are exactly the volume's missing tower: the building hides them all
  assert.equal(after.buildingsCoverMissing, true);
  // re-converting the volume on the same grid keeps the buildings
  convertOk('--out', out, ...georeferencedVolume());
  assert.equal(readDatasetJson(out).buildings, 'buildings.x3d');
  assert.deepEqual(readDatasetJson(out).buildingsExtent, [8, 8, 0, 20, 20, 12]);
  assert.equal(readDatasetJson(out).buildingsCoverMissing, undefined, 'not carried over');

  // a missing voxel outside every building: the buildings no longer hide them all
  const aloft = fresh('joined-aloft');
  convertOk(
    '--out',
    aloft,
    ...georeferencedVolume({ floating: true }),
    '--buildings',
    `${base}.shp`,
  );
  assert.equal(readDatasetJson(aloft).buildings, 'buildings.x3d');
  assert.equal(readDatasetJson(aloft).buildingsCoverMissing, undefined);
});

test('buildings without a CRS cannot join a georeferenced dataset unless --crs says theirs', () => {
  const out = fresh('nocrs');
  convertOk('--out', out, ...georeferencedVolume());
  const before = fs.readFileSync(path.join(out, 'dataset.json'), 'utf8');
  const base = path.join(folder, 'nocrs-footprints');
  writePolygonShapefile(
    base,
    [
      {
        rings: [
          [
            [440008, 4474008],
            [440020, 4474008],
            [440020, 4474020],
          ],
        ],
        properties: { height: 5 },
      },
    ],
    [{ name: 'height', type: 'N', length: 5 }],
  );
  const result = convert('--out', out, '--buildings', `${base}.shp`);
  assert.equal(result.code, 1);
  assert.match(
    result.stderr,
    /the buildings name no CRS and the dataset is in EPSG:25830; give --crs EPSG:CODE for the buildings/,
  );
  assert.equal(
    fs.readFileSync(path.join(out, 'dataset.json'), 'utf8'),
    before,
    'the dataset is untouched',
  );
  convertOk('--out', out, '--buildings', `${base}.shp`, '--crs', 'EPSG:25830');
});

test('--buildings mask extrudes the missing columns into merged blocks', () => {
  const out = fresh('mask');
  const { stdout } = convertOk(
    '--out',
    out,
    '--var',
    `temperature=${smallVolume()}`,
    '--buildings',
    'mask',
  );
  assert.match(stdout, /1 buildings/);
  const dataset = readDatasetJson(out);
  assert.deepEqual(dataset.buildingsExtent, [8, 8, 0, 20, 20, 12]);
  const { shapes } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
  const triangles = shapes.reduce((sum, shape) => sum + shape.indices.length / 3, 0);
  assert.equal(
    triangles,
    2 + 4 * 2,
    'one roof rectangle and four walls for a 3 × 3 × 3 voxel tower',
  );
  assert.equal(dataset.buildingsCoverMissing, true, 'the blocks hide every missing voxel');

  // a missing voxel aloft is no building: the blocks no longer hide every missing voxel
  const aloft = fresh('mask-aloft');
  const { stderr } = convertOk(
    '--out',
    aloft,
    '--var',
    `temperature=${smallVolume({ floating: true })}`,
    '--buildings',
    'mask',
  );
  assert.match(stderr, /skipped 1 missing voxels not standing on the ground/);
  assert.equal(readDatasetJson(aloft).buildingsCoverMissing, undefined);
});

const madrid = sharedData('madrid-aqm/greyscale');
test(
  'the Madrid slices get buildings from their mask, far fewer triangles than voxel boxes',
  { skip: madrid.skip },
  () => {
    const out = fresh('madrid');
    convertOk(
      '--out',
      out,
      '--var',
      `temperature=${madrid.file}/*.png`,
      '--range',
      'temperature=298:313',
      '--spacing',
      '4,4,4',
      '--buildings',
      'mask',
      '--quiet',
    );
    const { ids, shapes } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
    const triangles = shapes.reduce((sum, shape) => sum + shape.indices.length / 3, 0);
    const columns = 22680 / 1; // missing voxels
    assert.ok(ids.size > 5, `${ids.size} blocks`);
    assert.ok(triangles < columns, `${triangles} triangles for ${columns} missing voxels`);
  },
);
