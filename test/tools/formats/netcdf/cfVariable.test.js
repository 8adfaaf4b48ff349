import test from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openNetcdf } from '../../../../tools/formats/netcdf/netcdfFile.js';
import { describeCfVariable, readCfFrame } from '../../../../tools/formats/netcdf/cfVariable.js';
import { axis, writeNetcdfFile } from '../../../helpers/netcdfRun.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { sharedData } from '../../../helpers/sharedData.js';

const folder = temporaryFolder();

/** A CF file: theta(time, lev, lat, lon) packed as short with a negative scale factor. */
function cfFixture() {
  const [nt, nz, ny, nx] = [2, 3, 4, 5];
  const physical = (t, k, j, i) => 290 + t + 2 * k + 0.5 * j + 0.1 * i;
  const scale = -0.01;
  const offset = 300;
  const data = [];
  for (let t = 0; t < nt; t++)
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          // lat is stored north to south and pressure levels top first: the reader must flip both
          data.push(Math.round((physical(t, nz - 1 - k, ny - 1 - j, i) - offset) / scale));
        }
  data[7] = -32767; // the fill value
  data[8] = 30000; // outside valid_range
  const file = writeNetcdfFile(path.join(folder, 'cf.nc'), {
    axes: {
      time: axis([10, 10.5], { units: 'minutes since 2020-07-01 12:00:00' }),
      lev: axis([700, 850, 1000], { units: 'hPa', positive: 'down' }, 'float'),
      lat: axis([40.3, 40.2, 40.1, 40.0], { units: 'degrees_north' }, 'float'),
      lon: axis([-3.8, -3.7, -3.6, -3.5, -3.4], { units: 'degrees_east' }, 'float'),
    },
    variables: [
      {
        name: 'theta',
        dimensions: ['time', 'lev', 'lat', 'lon'],
        type: 'short',
        attributes: {
          units: 'K',
          long_name: 'potential temperature',
          scale_factor: { type: 'float', values: [scale] },
          add_offset: { type: 'float', values: [offset] },
          _FillValue: { type: 'short', values: [-32767] },
          valid_range: { type: 'short', values: [-20000, 20000] },
        },
        data,
      },
      { name: 'ground', dimensions: ['lon'], type: 'float', data: [1, 2, 3, 4, 5] },
    ],
  });
  return { file, physical, shape: [nt, nz, ny, nx] };
}

test('CF: packing with a negative scale factor, fill value, valid range, flipped axes, time in seconds', async () => {
  const { file, physical, shape } = cfFixture();
  const nc = await openNetcdf(file);
  assert.equal(nc.format, 'netcdf-3');
  const description = describeCfVariable(nc, 'theta');
  const [nt, nz, ny, nx] = shape;
  assert.deepEqual(description.grid.dimensions, [nx, ny, nz]);
  assert.equal(description.grid.crs, 'EPSG:4326');
  assert.equal(description.units, 'K');
  assert.deepEqual(description.times, [0, 30]);
  assert.equal(description.startTime, '2020-07-01T12:10:00.000Z');
  assert.deepEqual(description.grid.levels.values, [1000, 850, 700]);
  for (let t = 0; t < nt; t++) {
    const values = readCfFrame(nc, description, t);
    let missing = 0;
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          const value = values[i + nx * (j + ny * k)];
          if (Number.isNaN(value)) {
            missing++;
            continue;
          }
          assert.ok(
            Math.abs(value - physical(t, k, j, i)) < 1e-3,
            `t=${t} (${i},${j},${k}): ${value} vs ${physical(t, k, j, i)}`,
          );
        }
    assert.equal(missing, t === 0 ? 2 : 0);
  }
});

test('a variable that does not exist lists the ones that do', async () => {
  const nc = await openNetcdf(cfFixture().file);
  assert.throws(
    () => describeCfVariable(nc, 'temp'),
    /no variable "temp"; the file has theta\(time,lev,lat,lon\)/,
  );
});

test('a variable with the wrong dimensions says how many it has', async () => {
  const nc = await openNetcdf(cfFixture().file);
  assert.throws(
    () => describeCfVariable(nc, 'ground'),
    /"ground" has 1 dimension\(s\) \(lon\); Canyon needs 2 to 4/,
  );
});

const gfs4 = sharedData('netcdf/GFS_test.nc');
const gfs3 = sharedData('netcdf/GFS_test.nc3.nc');
test(
  'GFS: the NetCDF-4 file and its NetCDF-3 copy read the same',
  { skip: gfs4.skip || gfs3.skip },
  async () => {
    const [a, b] = [await openNetcdf(gfs4.file), await openNetcdf(gfs3.file)];
    assert.deepEqual([a.format, b.format], ['netcdf-4', 'netcdf-3']);
    for (const name of ['Temperature_isobaric', 'u-component_of_wind_isobaric']) {
      const [da, db] = [describeCfVariable(a, name), describeCfVariable(b, name)];
      assert.deepEqual(da.grid, db.grid);
      assert.deepEqual(da.grid.dimensions, [101, 46, 26]);
      assert.equal(da.units, db.units);
      assert.deepEqual(da.times, db.times);
      assert.deepEqual(readCfFrame(a, da, 0), readCfFrame(b, db, 0));
    }
    a.close();
  },
);

const wrf = sharedData('netcdf/ci_test_file.nc');
test('WRF: staggered U, V and W are averaged to the mass grid', { skip: wrf.skip }, async () => {
  const nc = await openNetcdf(wrf.file);
  const mass = describeCfVariable(nc, 'T');
  assert.deepEqual(mass.grid.dimensions, [48, 48, 14]);
  assert.deepEqual(mass.times, [0, 10800, 21600, 32400]);
  for (const [name, axis, shape] of [
    ['U', 'x', [14, 48, 49]],
    ['V', 'y', [14, 49, 48]],
    ['W', 'z', [15, 48, 48]],
  ]) {
    const description = describeCfVariable(nc, name);
    assert.deepEqual(description.grid.dimensions, [48, 48, 14], name);
    assert.equal(description.units, 'm s-1');
    const raw = nc.read(name, { 0: 2 });
    const values = readCfFrame(nc, description, 2);
    const [, sy, sx] = shape;
    const at = (k, j, i) => raw[i + sx * (j + sy * k)];
    for (const [i, j, k] of [
      [0, 0, 0],
      [47, 47, 13],
      [20, 31, 5],
    ]) {
      const next =
        axis === 'x' ? at(k, j, i + 1) : axis === 'y' ? at(k, j + 1, i) : at(k + 1, j, i);
      assert.ok(
        Math.abs(values[i + 48 * (j + 48 * k)] - (at(k, j, i) + next) / 2) < 1e-5,
        `${name} (${i},${j},${k})`,
      );
    }
  }
  nc.close();
});
