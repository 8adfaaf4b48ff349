// WRF's own meaning (tools/formats/netcdf/wrf.js, wrfLevels.js, wrfProjection.js): θ as theta
// from T (T itself kept as the file holds it),
// heights from PH + PHB with every column interpolated onto the mean levels, the map projection as
// the grid's CRS with the origin at the domain's south-west corner, and tk and pressure.
// The real files are in ../shared/data (SOURCES.md); those tests skip, saying why, without them.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import proj4 from 'proj4';
import { openNetcdf } from '../../../../tools/formats/netcdf/netcdfFile.js';
import * as netcdf from '../../../../tools/formats/netcdf/index.js';
import { readCfFrame } from '../../../../tools/formats/netcdf/cfVariable.js';
import { describeWrfVariable, isWrf, readWrfFrame } from '../../../../tools/formats/netcdf/wrf.js';
import { followTerrain } from '../../../../tools/formats/netcdf/wrfLevels.js';
import { wrfProjection } from '../../../../tools/formats/netcdf/wrfProjection.js';
import { isGeographic, projector } from '../../../../tools/buildings/geometry/crs.js';
import { levelFaces } from '../../../../src/shared/levels.js';
import { writePolygonShapefile } from '../../../../tools/fixtures/shapefileWriter.js';
import { writeNetcdfFile } from '../../../helpers/netcdfRun.js';
import { runTool } from '../../../helpers/runTool.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { sharedData } from '../../../helpers/sharedData.js';

const folder = temporaryFolder();
const WGS84 =
  'GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",6378137,298.257223563]],' +
  'PRIMEM["Greenwich",0],UNIT["Degree",0.017453292519943295]]';
const FILES = ['wrf/wrf_d01_allvars_cropped.nc', 'netcdf/ci_test_file.nc'].map(sharedData);

/** A variable's time step t as plain numbers, straight from the file. */
function raw(nc, name, t = 0) {
  const variable = nc.variables.get(name);
  const timed = variable.dimensions[0] === 'Time';
  return Array.from(nc.read(name, timed ? { 0: t } : {}), Number);
}

/** Each column's full-level heights above its ground, computed here from the file's PH, PHB, HGT. */
function fullLevelHeights(nc, t) {
  const [nzs, ny, nx] = nc.variables.get('PH').shape.slice(1);
  const [ph, phb, hgt] = [raw(nc, 'PH', t), raw(nc, 'PHB', t), raw(nc, 'HGT', t)];
  const columns = nx * ny;
  return Array.from({ length: columns }, (_, c) =>
    Array.from(
      { length: nzs },
      (_, k) => (ph[c + columns * k] + phb[c + columns * k]) / 9.81 - hgt[c],
    ),
  );
}

for (const { file, skip } of FILES) {
  const short = path.basename(file);

  test(
    `WRF ${short}: theta is θ = T + 300 K, told by the global attributes`,
    { skip },
    async () => {
      const nc = await openNetcdf(file);
      assert.ok(isWrf(nc));
      const { parts, notes } = describeWrfVariable([nc], 'theta');
      const [theta] = parts;
      assert.equal(theta.units, 'K');
      assert.match(theta.longName, /^potential temperature/);
      assert.ok(
        notes.some((note) =>
          /theta derived from T: potential temperature \(WRF T \+ 300 K\)/.test(note),
        ),
        notes.join('\n'),
      );
      // on the model's own levels (before the columns are interpolated): exactly T + 300
      const t = raw(nc, 'T', 1);
      const flat = { ...theta, wrf: { ...theta.wrf, terrain: false } };
      const values = readWrfFrame(nc, flat, 1);
      for (let n = 0; n < t.length; n += 97) assert.ok(Math.abs(values[n] - (t[n] + 300)) < 1e-3);
      // interpolated in height, each value stays within its column's range
      const interpolated = readWrfFrame(nc, theta, 1);
      const [low, high] = [Math.min(...t) + 300, Math.max(...t) + 300];
      for (const value of interpolated)
        if (value === value) assert.ok(value >= low - 1e-3 && value <= high + 1e-3);
      nc.close();
    },
  );

  test(
    `WRF ${short}: T named on its own stays WRF's perturbation θ − 300 K, and says so`,
    { skip },
    async () => {
      const nc = await openNetcdf(file);
      const { parts, notes } = describeWrfVariable([nc], 'T');
      const [perturbation] = parts;
      assert.equal(perturbation.units, 'K');
      assert.match(perturbation.longName, /^perturbation potential temperature \(θ − 300 K\)/);
      assert.ok(
        notes.some((note) =>
          /T is WRF's perturbation .* kept as the file holds it; for θ name theta/.test(note),
        ),
        notes.join('\n'),
      );
      const t = raw(nc, 'T', 1);
      const values = readCfFrame(nc, perturbation, 1);
      for (let n = 0; n < t.length; n += 97) assert.ok(Math.abs(values[n] - t[n]) < 1e-3);
      // a perturbation of a few tens of K, not θ (the old reading gave 317–480 K)
      const finite = readWrfFrame(nc, perturbation, 1).filter((value) => value === value);
      assert.ok(Math.max(...finite.map(Math.abs)) < 250, `${Math.max(...finite)}`);
      nc.close();
    },
  );

  test(
    `WRF ${short}: layers at their mean heights above ground from PH + PHB, top at the model top`,
    { skip },
    async () => {
      const nc = await openNetcdf(file);
      const { parts, notes } = describeWrfVariable([nc], 'T');
      const { grid } = parts[0];
      const [nx, ny, nz] = grid.dimensions;
      const steps = nc.variables.get('PH').shape[0];
      // the mean full-level heights, computed here
      const mean = new Array(nz + 1).fill(0);
      for (let t = 0; t < steps; t++)
        for (const column of fullLevelHeights(nc, t))
          column.forEach((height, k) => (mean[k] += height / (steps * nx * ny)));
      const modelTop = mean[nz];
      assert.ok(Array.isArray(grid.levels) && grid.levels.length === nz);
      assert.equal(grid.origin[2], 0);
      const faces = levelFaces(grid.levels);
      for (let k = 1; k <= nz; k++)
        assert.ok(Math.abs(faces[k] - mean[k]) < 0.05, `face ${k}: ${faces[k]} vs ${mean[k]}`);
      for (let k = 0; k < nz; k++)
        assert.ok(Math.abs(grid.levels[k] - (mean[k] + mean[k + 1]) / 2) < 0.01);
      assert.ok(Math.abs(faces[nz] - modelTop) < 0.02 * modelTop, `${faces[nz]} vs ${modelTop}`);
      assert.ok(Math.abs(grid.spacing[2] * nz - modelTop) < 0.02 * modelTop);
      assert.ok(modelTop > 5000, `${modelTop} m: metres, not eta`);
      assert.ok(notes.some((note) => /heights above the ground from PH\+PHB/.test(note)));
      nc.close();
    },
  );

  test(
    `WRF ${short}: each column is interpolated in height onto the mean levels`,
    { skip },
    async () => {
      const nc = await openNetcdf(file);
      const { parts } = describeWrfVariable([nc], 'theta');
      const theta = parts[0];
      const [nx, ny, nz] = theta.grid.dimensions;
      const columns = nx * ny;
      const t = 2;
      const values = readWrfFrame(nc, theta, t);
      const native = raw(nc, 'T', t).map((value) => value + 300);
      const heights = fullLevelHeights(nc, t);
      let missing = 0;
      let expectedMissing = 0;
      for (let c = 0; c < columns; c++) {
        const faces = heights[c];
        const centres = faces.slice(0, nz).map((face, k) => (face + faces[k + 1]) / 2);
        for (let k = 0; k < nz; k++) {
          const height = theta.grid.levels[k];
          const value = values[c + columns * k];
          if (value !== value) missing++;
          if (height > faces[nz]) {
            // above this column's model top
            expectedMissing++;
            continue;
          }
          let expected;
          if (height <= centres[0]) expected = native[c];
          else if (height >= centres[nz - 1]) expected = native[c + columns * (nz - 1)];
          else {
            const m = centres.findIndex(
              (centre, n) => centre <= height && height <= centres[n + 1],
            );
            const w = (height - centres[m]) / (centres[m + 1] - centres[m]);
            expected = native[c + columns * m] * (1 - w) + native[c + columns * (m + 1)] * w;
          }
          assert.ok(
            Math.abs(value - expected) < 1e-3,
            `column ${c} layer ${k}: ${value} vs ${expected}`,
          );
        }
      }
      assert.equal(missing, expectedMissing);
      nc.close();
    },
  );

  test(
    `WRF ${short}: the CRS and origin put every cell where XLONG/XLAT say`,
    { skip },
    async () => {
      const nc = await openNetcdf(file);
      const { grid } = describeWrfVariable([nc], 'T').parts[0];
      const [nx, ny] = grid.dimensions;
      const [dx, dy] = grid.spacing;
      assert.match(grid.crs, /\+a=6370000 \+b=6370000/);
      assert.equal(isGeographic(grid.crs), false);
      const [lon, lat] = [raw(nc, 'XLONG'), raw(nc, 'XLAT')];
      // through proj4, and through the buildings' reprojection from WGS 84 degrees
      const forward = proj4(grid.crs).forward;
      const fromDegrees = projector('EPSG:4326', grid.crs);
      for (const [i, j] of [
        [0, 0],
        [nx - 1, ny - 1],
        [nx - 1, 0],
        [Math.floor(nx / 2), Math.floor(ny / 3)],
      ]) {
        const n = i + nx * j;
        const centre = [grid.origin[0] + (i + 0.5) * dx, grid.origin[1] + (j + 0.5) * dy];
        for (const [x, y] of [forward([lon[n], lat[n]]), fromDegrees([lon[n], lat[n]])]) {
          assert.ok(Math.hypot(x - centre[0], y - centre[1]) < 0.01 * dx, `cell (${i}, ${j})`);
        }
      }
      // a point in UTM reaches the grid as it would through WGS 84 degrees
      const utm = `EPSG:${32600 + Math.floor((lon[0] + 180) / 6) + 1}`;
      const point = proj4('EPSG:4326', utm).forward([lon[0], lat[0]]);
      const [x, y] = projector(utm, grid.crs)(point);
      assert.ok(Math.hypot(x - grid.origin[0] - dx / 2, y - grid.origin[1] - dy / 2) < 0.01 * dx);
      nc.close();
    },
  );
}

const ci = sharedData('netcdf/ci_test_file.nc');
test(
  'WRF: tk and pressure derived from T, P and PB as wrf-python does',
  { skip: ci.skip },
  async () => {
    const nc = await openNetcdf(ci.file);
    const names = netcdf.variables([nc]).map((variable) => variable.name);
    for (const name of ['theta', 'tk', 'pressure']) assert.ok(names.includes(name), name);
    const [tk] = describeWrfVariable([nc], 'tk').parts;
    const [pressure] = describeWrfVariable([nc], 'pressure').parts;
    assert.equal(tk.units, 'K');
    assert.equal(pressure.units, 'Pa');
    // on the model's levels (no interpolation), straight from the formulas
    const flat = (description) => ({ ...description, wrf: { ...description.wrf, terrain: false } });
    const [t, p, pb] = ['T', 'P', 'PB'].map((name) => raw(nc, name, 3));
    const tkValues = readWrfFrame(nc, flat(tk), 3);
    const pValues = readWrfFrame(nc, flat(pressure), 3);
    for (let n = 0; n < t.length; n += 131) {
      const expected = (t[n] + 300) * ((p[n] + pb[n]) / 100000) ** (287 / 1004.5);
      assert.ok(Math.abs(tkValues[n] - expected) < 1e-3, `${tkValues[n]} vs ${expected}`);
      assert.ok(Math.abs(pValues[n] - (p[n] + pb[n])) < 0.02);
    }
    const finite = readWrfFrame(nc, tk, 3).filter((value) => value === value);
    assert.ok(Math.min(...finite) > 230 && Math.max(...finite) < 310);
    // and both on the same levels as T
    assert.deepEqual(tk.grid, describeWrfVariable([nc], 'T').parts[0].grid);
    nc.close();
  },
);

test('followTerrain: linear in height, the lowest and top layers held, above the top missing', () => {
  // two columns of 3 layers: one with the mean faces, one squeezed (high ground)
  const centres = [10, 30, 60];
  const faces = new Float64Array([0, 0, 20, 16, 40, 32, 80, 48]);
  const values = new Float32Array([1, 10, 2, 20, 3, 30]);
  followTerrain(values, [2, 1, 3], faces, centres);
  // column 0's own centres are 10, 30, 60: unchanged
  assert.deepEqual(Array.from(values.filter((_, n) => n % 2 === 0)), [1, 2, 3]);
  // column 1's are 8, 24, 40 with its top at 48: 10 m lies between 8 and 24, 30 m between 24
  // and 40, 60 m above its top
  assert.ok(Math.abs(values[1] - (10 + (10 * 2) / 16)) < 1e-5);
  assert.ok(Math.abs(values[3] - (20 + (10 * 6) / 16)) < 1e-5);
  assert.ok(Number.isNaN(values[5]));
});

/** A small WRF-like NetCDF-3 file: T on 3 eta levels, XLAT/XLONG from a projection, no PH/PHB. */
function syntheticWrf(name, attributes, definition, { time, faces, terrain } = {}) {
  const [nx, ny, nz, dx] = [4, 3, 3, 12000];
  const inverse = proj4(definition).inverse;
  const lon = [];
  const lat = [];
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) {
      const [x, y] = inverse([250000 + (i + 0.5) * dx, -40000 + (j + 0.5) * dx]);
      lon.push(x);
      lat.push(y);
    }
  const file = path.join(folder, name);
  const float = (value) => ({ type: 'float', values: [value] });
  const globals = { DX: float(dx), DY: float(dx) };
  for (const [key, value] of Object.entries(attributes))
    globals[key] =
      typeof value === 'string'
        ? value
        : key === 'MAP_PROJ'
          ? { type: 'int', values: [value] }
          : float(value);
  // optionally its time, and its full levels' heights above the ground (the same in every
  // column) over a terrain of one height per column, as PH + PHB
  const extra = [];
  if (time)
    extra.push({
      name: 'Times',
      dimensions: ['Time', 'DateStrLen'],
      type: 'char',
      data: Array.from(time),
    });
  if (faces) {
    const grid = ['Time', 'bottom_top_stag', 'south_north', 'west_east'];
    const phb = faces.flatMap((face) => terrain.map((ground) => 9.81 * (ground + face)));
    extra.push(
      { name: 'PH', dimensions: grid, type: 'float', data: phb.map(() => 0) },
      { name: 'PHB', dimensions: grid, type: 'double', data: phb },
      {
        name: 'HGT',
        dimensions: ['Time', 'south_north', 'west_east'],
        type: 'float',
        data: terrain,
      },
    );
  }
  writeNetcdfFile(file, {
    dimensions: {
      Time: 1,
      bottom_top: nz,
      bottom_top_stag: nz + 1,
      south_north: ny,
      west_east: nx,
      DateStrLen: 19,
    },
    record: 'Time',
    attributes: globals,
    variables: [
      { name: 'ZNU', dimensions: ['Time', 'bottom_top'], type: 'float', data: [0.99, 0.95, 0.8] },
      {
        name: 'XLAT',
        dimensions: ['Time', 'south_north', 'west_east'],
        type: 'float',
        data: lat,
      },
      {
        name: 'XLONG',
        dimensions: ['Time', 'south_north', 'west_east'],
        type: 'float',
        data: lon,
      },
      {
        name: 'T',
        dimensions: ['Time', 'bottom_top', 'south_north', 'west_east'],
        type: 'float',
        attributes: { units: 'K', description: 'perturbation potential temperature (theta-t0)' },
        data: Array.from({ length: nx * ny * nz }, (_, n) =>
          faces ? Math.floor(n / (nx * ny)) : n / 10,
        ),
      },
      ...extra,
    ],
  });
  return { file, origin: [250000, -40000] };
}

const R = '+a=6370000 +b=6370000';
for (const [code, attributes, definition] of [
  [2, { TRUELAT1: 60, STAND_LON: -100 }, `+proj=stere +lat_0=90 +lat_ts=60 +lon_0=-100 ${R}`],
  [6, { POLE_LAT: 90, STAND_LON: 0 }, `+proj=eqc +lat_ts=0 +lat_0=0 +lon_0=0 ${R}`],
  [
    1,
    { TRUELAT1: 45, TRUELAT2: 55, STAND_LON: 10, MOAD_CEN_LAT: 50 },
    `+proj=lcc +lat_1=45 +lat_2=55 +lat_0=50 +lon_0=10 ${R}`,
  ],
  [3, { TRUELAT1: 20, STAND_LON: 150 }, `+proj=merc +lat_ts=20 +lon_0=150 ${R}`],
]) {
  test(`WRF MAP_PROJ ${code}: a proj4 CRS with the origin at the domain's south-west corner`, async () => {
    // a WRF file under its native name: colons, no extension; told by its attributes
    const { file, origin } = syntheticWrf(
      `wrfout_d0${code}_2018-07-19_10:00:00`,
      { MAP_PROJ: code, ...attributes },
      definition,
    );
    const nc = await openNetcdf(file);
    const { parts, notes } = describeWrfVariable([nc], 'theta');
    const { grid } = parts[0];
    assert.equal(grid.crs, wrfProjection(nc.attributes).crs);
    assert.ok(
      Math.abs(grid.origin[0] - origin[0]) < 1 && Math.abs(grid.origin[1] - origin[1]) < 1,
      `${grid.origin}`,
    );
    // no PH/PHB: eta for reference, evenly drawn, and the log says so
    assert.deepEqual(grid.levels, { values: [0.99, 0.95, 0.8].map(Math.fround), units: 'eta' });
    assert.ok(
      notes.some((note) => /levels are eta, no PH\/PHB: drawn as evenly spaced layers/.test(note)),
      notes.join('\n'),
    );
    assert.ok(Math.abs(readWrfFrame(nc, parts[0], 0)[5] - (300 + 0.5)) < 1e-5);
    nc.close();
  });
}

test('a rotated lat-lon grid gets no CRS, and says why', async () => {
  const { file } = syntheticWrf(
    'rotated.nc',
    { MAP_PROJ: 6, POLE_LAT: 40, STAND_LON: 0 },
    `+proj=eqc ${R}`,
  );
  const nc = await openNetcdf(file);
  const { parts, notes } = describeWrfVariable([nc], 'T');
  assert.equal(parts[0].grid.crs, null);
  assert.ok(notes.some((note) => /pole is rotated \(POLE_LAT 40\)/.test(note)));
  nc.close();
});

test('without WRF attributes a variable T is left as the file gives it', async () => {
  const { file } = syntheticWrf('plain.nc', {}, `+proj=eqc ${R}`);
  const nc = await openNetcdf(file);
  assert.equal(isWrf(nc), false);
  const meta = netcdf.metadata([nc], 'T', {});
  assert.equal(meta.grid.crs, null);
  const { values } = await netcdf.readFrame(meta.frames[0]);
  assert.ok(Math.abs(values[5] - 0.5) < 1e-6);
  nc.close();
});

test(
  'WRF: buildings in WGS 84 degrees land on the cells whose XLONG/XLAT they share',
  { skip: ci.skip },
  async () => {
    const nc = await openNetcdf(ci.file);
    const [lon, lat] = [raw(nc, 'XLONG'), raw(nc, 'XLAT')];
    nc.close();
    // one footprint between the centres of cells (10, 12) and (11, 13), clockwise
    const at = (i, j) => [lon[i + 48 * j], lat[i + 48 * j]];
    const base = path.join(folder, 'footprint');
    writePolygonShapefile(
      base,
      [
        {
          rings: [[at(10, 12), at(10, 13), at(11, 13), at(11, 12), at(10, 12)]],
          properties: { height: 30 },
        },
      ],
      [{ name: 'height', type: 'N', length: 8, decimals: 1 }],
      WGS84,
    );
    const out = path.join(folder, 'wrf-buildings');
    const { code, stderr } = runTool('tools/convert.js', [
      '--out',
      out,
      '--var',
      `theta=${ci.file}:theta`,
      '--buildings',
      `${base}.shp`,
    ]);
    assert.equal(code, 0, stderr);
    const dataset = JSON.parse(fs.readFileSync(path.join(out, 'dataset.json'), 'utf8'));
    assert.match(dataset.grid.crs, /^\+proj=merc /);
    const [x0, y0, z0, x1, y1, z1] = dataset.buildingsExtent;
    const dx = 10000;
    for (const [value, expected] of [
      [x0, 10.5 * dx],
      [y0, 12.5 * dx],
      [x1, 11.5 * dx],
      [y1, 13.5 * dx],
    ])
      assert.ok(Math.abs(value - expected) < 0.01 * dx, `${dataset.buildingsExtent}`);
    assert.deepEqual([z0, z1], [0, 30]);
  },
);

test('WRF hourly files: one set of levels, the mean of all files, and each file interpolated onto it', async () => {
  const lcc = `+proj=lcc +lat_1=45 +lat_2=55 +lat_0=50 +lon_0=10 ${R}`;
  const attributes = { MAP_PROJ: 1, TRUELAT1: 45, TRUELAT2: 55, STAND_LON: 10, MOAD_CEN_LAT: 50 };
  const terrain = [0, 100, 250, 0, 0, 30, 0, 0, 0, 0, 500, 0];
  // T = 0, 1, 2 K by layer; the full levels at 0, 40, 100, 200 m above the ground at 10:00 and at
  // 0, 60, 140, 240 m at 11:00: the mean faces 0, 50, 120, 220, the centres 25, 85, 170
  const files = [
    ['wrfout_d01_2018-07-19_11:00:00', '2018-07-19_11:00:00', [0, 60, 140, 240]],
    ['wrfout_d01_2018-07-19_10:00:00', '2018-07-19_10:00:00', [0, 40, 100, 200]],
  ].map(
    ([name, time, faces]) => syntheticWrf(name, attributes, lcc, { time, faces, terrain }).file,
  );
  const opened = await netcdf.open(files);
  const meta = netcdf.metadata(opened, 'theta', {});
  netcdf.close(opened);
  assert.deepEqual(meta.grid.levels, [25, 85, 170]);
  assert.ok(Math.abs(meta.grid.spacing[2] - 220 / 3) < 1e-9);
  assert.deepEqual(meta.times, [0, 3600]);
  assert.equal(meta.frames.length, 2);
  // 10:00 (centres 20, 70, 150) and 11:00 (30, 100, 190), every column alike whatever its ground
  const expected = [
    [300 + 5 / 50, 301 + 15 / 80, 302],
    [300, 300 + 55 / 70, 301 + 70 / 90],
  ];
  for (const [t, layers] of expected.entries()) {
    const { values } = await netcdf.readFrame(meta.frames[t]);
    for (let k = 0; k < 3; k++)
      for (let c = 0; c < 12; c++)
        assert.ok(
          Math.abs(values[c + 12 * k] - layers[k]) < 1e-4,
          `t ${t} layer ${k}: ${values[c + 12 * k]}`,
        );
  }
});
