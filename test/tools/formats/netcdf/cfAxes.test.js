// Axes of NetCDF variables: staggered grids found by coordinate value whatever their names (a
// PALM-like and a DALES-named file written here), averaged from valid faces only; the ghost level;
// what cannot be resolved is refused with both grids in full.
import test from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openNetcdf } from '../../../../tools/formats/netcdf/netcdfFile.js';
import { describeCfVariable, readCfFrame } from '../../../../tools/formats/netcdf/cfVariable.js';
import { coordinateLattice } from '../../../../tools/convert/regularAxis.js';
import { writePolygonShapefile } from '../../../../tools/fixtures/shapefileWriter.js';
import { fromGridFrame } from '../../../../src/shared/gridRotation.js';
import { axis, convert, fileVariables, writeNetcdfFile } from '../../../helpers/netcdfRun.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { convertOk } from '../../../helpers/runTool.js';

const folder = temporaryFolder();
const FILL = -999999;
const double = (values) => ({ type: 'double', values: [values].flat() });

/** The axes ({ name: values }) in these units: the time in `time`, every other in `length`. */
const inUnits = (axes, time, length) =>
  Object.fromEntries(
    Object.entries(axes).map(([name, values]) => [
      name,
      axis(values, { units: name === 'time' ? time : length }),
    ]),
  );

/** A linear field: the mean of two faces is exactly its value at the centre between them. */
const field = (t, x, y, z) => 0.5 * x - 0.25 * y + 0.125 * z + t;

/** Samples `field` on (time, z, y, x) coordinate values, C order. */
function sample(times, zs, ys, xs, skip = () => false) {
  const data = [];
  times.forEach((_, t) => {
    for (const z of zs)
      for (const y of ys)
        for (const x of xs) data.push(skip(t, x, y, z) ? FILL : field(t, x, y, z));
  });
  return data;
}

/** PALM's layout: x, y, zu_3d centres (zu_3d with its ghost level 0), xu, yv, zw_3d faces. */
function palmFixture({ xu = [0, 2, 4, 6], rotation = 0 } = {}) {
  const axes = {
    time: [0, 60],
    zu_3d: [0, 1, 3, 5],
    zw_3d: [0, 2, 4, 6],
    y: [1, 3, 5],
    yv: [0, 2, 4],
    x: [1, 3, 5, 7],
    xu,
  };
  const variable = (name, dims, data) => ({
    name,
    dimensions: ['time', ...dims],
    type: 'float',
    attributes: { units: 'm/s', _FillValue: { type: 'float', values: [FILL] } },
    data,
  });
  // one u face is missing: at xu = 2, y = 3, zu = 3 in both frames
  const missingFace = (t, x, y, z) => x === 2 && y === 3 && z === 3;
  return writeNetcdfFile(path.join(folder, `palm-${xu.join('_')}-${rotation}.nc`), {
    axes: inUnits(axes, 'seconds', 'meters'),
    attributes: {
      origin_x: double(1000),
      origin_y: double(2000),
      origin_z: double(4),
      origin_time: '2019-03-06 10:00:00 +00',
      rotation_angle: double(rotation),
    },
    variables: [
      variable('theta', ['zu_3d', 'y', 'x'], sample(axes.time, axes.zu_3d, axes.y, axes.x)),
      variable('q', ['zu_3d', 'y', 'x'], sample(axes.time, axes.zu_3d, axes.y, axes.x)),
      variable('u', ['zu_3d', 'y', 'xu'], sample(axes.time, axes.zu_3d, axes.y, xu, missingFace)),
      variable('v', ['zu_3d', 'yv', 'x'], sample(axes.time, axes.zu_3d, axes.yv, axes.x)),
      variable('w', ['zw_3d', 'y', 'x'], sample(axes.time, axes.zw_3d, axes.y, axes.x)),
    ],
  });
}

test('coordinateLattice: a regular axis, a PALM ghost level at the lowest face, an irregular axis', () => {
  assert.deepEqual(coordinateLattice([1, 3, 5]), {
    kind: 'regular',
    start: 0,
    count: 3,
    spacing: 2,
    low: 1,
    ghost: null,
  });
  const ghost = coordinateLattice([0, 1, 3, 5, 7], { ghost: true });
  assert.deepEqual(
    [ghost.kind, ghost.start, ghost.count, ghost.spacing, ghost.ghost],
    ['regular', 1, 4, 2, 0],
  );
  // top first: the ghost level is the last in the file
  const down = coordinateLattice([7, 5, 3, 1, 0], { ghost: true });
  assert.deepEqual([down.start, down.count, down.spacing], [0, 4, 2]);
  // not at the lowest face: irregular levels, nothing dropped
  assert.equal(coordinateLattice([0, 1.5, 3, 5, 7], { ghost: true }).kind, 'irregular');
  assert.equal(coordinateLattice([0, 1, 3, 5, 7]).kind, 'irregular');
  // a lattice with a gap is no lattice of the smaller step
  assert.equal(coordinateLattice([0, 1, 2, 4]).kind, 'irregular');
});

test('PALM-like: u on xu, v on yv, w on zw_3d are averaged onto the centres of theta from valid faces', async () => {
  const nc = await openNetcdf(palmFixture());
  const theta = describeCfVariable(nc, 'theta');
  assert.deepEqual(theta.grid.dimensions, [4, 3, 3]);
  assert.deepEqual(theta.grid.spacing, [2, 2, 2]);
  assert.deepEqual(theta.grid.origin, [1000, 2000, 4]);
  assert.equal(theta.startTime, '2019-03-06T10:00:00.000Z');
  assert.deepEqual(theta.times, [0, 60]);
  assert.match(
    theta.notes.join('\n'),
    /zu_3d level 0 meters lies at the lowest face.*dropped, dz 2/,
  );
  const [xs, ys, zs] = [
    [1, 3, 5, 7],
    [1, 3, 5],
    [1, 3, 5],
  ];
  for (const name of ['u', 'v', 'w']) {
    const description = describeCfVariable(nc, name);
    assert.deepEqual(description.grid, theta.grid, name);
    const stagger = { u: 'x', v: 'y', w: 'z' }[name];
    assert.equal(description.staggered[stagger], { u: 'xu', v: 'yv', w: 'zw_3d' }[name]);
    const values = readCfFrame(nc, description, 1);
    zs.forEach((z, k) =>
      ys.forEach((y, j) =>
        xs.forEach((x, i) => {
          let expected = field(1, x, y, z);
          if (name === 'u' && i === 3) expected = field(1, 6, y, z); // no face at x = 8: the one below
          if (name === 'v' && j === 2) expected = field(1, x, 4, z); // no face at y = 6
          if (name === 'u' && y === 3 && z === 3 && i === 0) expected = field(1, 0, y, z); // face 2 missing
          if (name === 'u' && y === 3 && z === 3 && i === 1) expected = field(1, 4, y, z);
          const value = values[i + 4 * (j + 3 * k)];
          assert.ok(
            Math.abs(value - expected) < 1e-5,
            `${name} (${i},${j},${k}): ${value} vs ${expected}`,
          );
        }),
      ),
    );
  }
  nc.close();
});

test('PALM-like: theta and u, v, w convert together with --wind, on a 2 m grid at the PALM origin', () => {
  const file = palmFixture();
  const vars = fileVariables(file, ['theta', 'u', 'v', 'w']);
  const dataset = convertOk(path.join(folder, 'palm-out'), ...vars, '--wind', 'u,v,w');
  assert.deepEqual(dataset.grid.spacing, [2, 2, 2]);
  assert.deepEqual(dataset.grid.origin, [1000, 2000, 4]);
  assert.equal(dataset.startTime, '2019-03-06T10:00:00.000Z');
  assert.deepEqual(dataset.times, [0, 60]);
});

test('a face grid that lies a quarter cell off is refused, naming both grids with their origins', () => {
  const file = palmFixture({ xu: [0.5, 2.5, 4.5, 6.5] });
  const result = convert(path.join(folder, 'palm-bad'), ...fileVariables(file, ['theta', 'u']));
  assert.equal(result.code, 1);
  assert.match(
    result.stderr,
    /^error: .*:u time step 0: grid 4×3×3 spacing 2,2,2 differs from theta .*: 4×3×3 spacing 2,2,2 \(origin 999\.5,2000,4 against 1000,2000,4\); frames of all variables must match/,
  );
});

/** uDALES/DALES names: xt, yt, zt centres and xm, ym, zm faces, time in "s", no axis attributes. */
function dalesFixture() {
  const axes = {
    time: [30, 90],
    zt: [0.5, 1.5, 2.5],
    zm: [0, 1, 2],
    yt: [1, 3],
    ym: [0, 2],
    xt: [1, 3, 5],
    xm: [0, 2, 4],
  };
  const variable = (name, dims, data) => ({
    name,
    dimensions: ['time', ...dims],
    type: 'float',
    data,
  });
  const file = writeNetcdfFile(path.join(folder, 'dales.nc'), {
    axes: inUnits(axes, 's', 'm'),
    variables: [
      variable('thl', ['zt', 'yt', 'xt'], sample(axes.time, axes.zt, axes.yt, axes.xt)),
      variable('u', ['zt', 'yt', 'xm'], sample(axes.time, axes.zt, axes.yt, axes.xm)),
      variable('v', ['zt', 'ym', 'xt'], sample(axes.time, axes.zt, axes.ym, axes.xt)),
      variable('w', ['zm', 'yt', 'xt'], sample(axes.time, axes.zm, axes.yt, axes.xt)),
    ],
  });
  return { file, axes };
}

test('DALES names: xm/ym/zm faces destaggered onto xt/yt/zt, spacing 2, 2, 1, times in "s"', async () => {
  const { file, axes } = dalesFixture();
  const nc = await openNetcdf(file);
  const thl = describeCfVariable(nc, 'thl');
  assert.deepEqual(thl.grid.dimensions, [3, 2, 3]);
  assert.deepEqual(thl.grid.spacing, [2, 2, 1]);
  assert.deepEqual(thl.grid.origin, [0, 0, 0]);
  assert.deepEqual(thl.times, [0, 60]);
  for (const name of ['u', 'v', 'w']) {
    const description = describeCfVariable(nc, name);
    assert.deepEqual(description.grid, thl.grid, name);
    const values = readCfFrame(nc, description, 0);
    axes.zt.forEach((z, k) =>
      axes.yt.forEach((y, j) =>
        axes.xt.forEach((x, i) => {
          // the top and the far sides have one face in the file: its value
          const upper = { u: i === 2, v: j === 1, w: k === 2 }[name];
          const half = { u: [1, 0, 0], v: [0, 1, 0], w: [0, 0, 0.5] }[name];
          const expected = upper
            ? field(0, x - half[0], y - half[1], z - half[2])
            : field(0, x, y, z);
          assert.ok(
            Math.abs(values[i + 3 * (j + 2 * k)] - expected) < 1e-5,
            `${name} (${i},${j},${k})`,
          );
        }),
      ),
    );
  }
  nc.close();
  const vars = fileVariables(file, ['thl', 'u', 'v', 'w']);
  const dataset = convertOk(path.join(folder, 'dales-out'), ...vars, '--wind', 'u,v,w');
  assert.deepEqual(dataset.grid.spacing, [2, 2, 1]);
});

test('a PALM rotation_angle turns the grid on the map: buildings from a map file land in its frame', async () => {
  const nc = await openNetcdf(palmFixture({ rotation: 30 }));
  const theta = describeCfVariable(nc, 'theta');
  assert.match(
    theta.notes.join('\n'),
    /rotation_angle 30°: the grid's y axis points 30° clockwise from north/,
  );
  assert.equal(theta.grid.rotation, 30);
  assert.deepEqual(theta.grid.origin, [1000, 2000, 4]);
  nc.close();
  // a 2 m square building 5 m up the grid's y axis: on the map, 30° clockwise from north
  const [cx, cy] = fromGridFrame([4, 5], 30);
  const square = [
    [-1, -1],
    [1, -1],
    [1, 1],
    [-1, 1],
    [-1, -1],
  ].map(([dx, dy]) => {
    const [east, north] = fromGridFrame([4 + dx, 5 + dy], 30);
    return [1000 + east, 2000 + north];
  });
  assert.ok(Math.hypot(cx, cy) > 0);
  const base = path.join(folder, 'turned');
  writePolygonShapefile(
    base,
    [{ rings: [square], properties: { height: 6 } }],
    [{ name: 'height', type: 'N', length: 8, decimals: 1 }],
  );
  const dataset = convertOk(
    path.join(folder, 'turned-out'),
    '--var',
    `theta=${palmFixture({ rotation: 30 })}:theta`,
    '--buildings',
    `${base}.shp`,
  );
  assert.equal(dataset.grid.rotation, 30);
  // in the grid's frame the building is square again, around (4, 5)
  const [x0, y0, , x1, y1, z1] = dataset.buildingsExtent;
  for (const [actual, expected] of [
    [x0, 3],
    [y0, 4],
    [x1, 5],
    [y1, 6],
    [z1, 6],
  ])
    assert.ok(Math.abs(actual - expected) < 0.02, `${dataset.buildingsExtent}`);
});

test('a stretched PALM axis: the ghost level told by zw_3d, levels at the centres, w averaged onto them', async () => {
  const axes = {
    time: [0],
    zu_3d: [0, 1, 3, 5.5, 9],
    zw_3d: [0, 2, 4, 7, 11],
    y: [1, 3],
    x: [1, 3],
  };
  const file = writeNetcdfFile(path.join(folder, 'stretched.nc'), {
    axes: inUnits(axes, 'seconds', 'meters'),
    variables: [
      ...['theta', 'q'].map((name) => ({
        name,
        dimensions: ['time', 'zu_3d', 'y', 'x'],
        type: 'float',
        data: sample(axes.time, axes.zu_3d, axes.y, axes.x),
      })),
      {
        name: 'w',
        dimensions: ['time', 'zw_3d', 'y', 'x'],
        type: 'float',
        data: sample(axes.time, axes.zw_3d, axes.y, axes.x),
      },
    ],
  });
  const nc = await openNetcdf(file);
  const theta = describeCfVariable(nc, 'theta');
  assert.deepEqual(theta.grid.dimensions, [2, 2, 4]);
  // heights in metres: centres above the bottom face (the ghost level at 0), drawn at their
  // heights; dz the mean of the layers 2, 2, 3 and 4 m thick
  assert.deepEqual(theta.grid.levels, [1, 3, 5.5, 9]);
  assert.equal(theta.grid.spacing[2], 11 / 4);
  assert.equal(theta.grid.origin[2], 0);
  assert.match(theta.notes.join('\n'), /zu_3d level 0 meters .*dropped, 4 levels kept/);
  const w = describeCfVariable(nc, 'w');
  assert.deepEqual(w.grid, theta.grid);
  const values = readCfFrame(nc, w, 0);
  // each centre is the mean of its faces: 1 of 0 and 2, 5.5 of 4 and 7, 9 of 7 and 11
  [1, 3, 5.5, 9].forEach((z, k) =>
    assert.ok(Math.abs(values[4 * k] - field(0, 1, 1, z)) < 1e-6, `level ${z}: ${values[4 * k]}`),
  );
  nc.close();
});
