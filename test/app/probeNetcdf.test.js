import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { FILL_FLOAT, probeNetcdf } from '../../src/app/probeNetcdf.js';
import { probeTable } from '../../src/app/probeTable.js';
import { openNetcdf3 } from '../../tools/formats/netcdf/netcdf3File.js';
import { probeExport } from '../helpers/probeExport.js';
import { netcdfHeader } from '../helpers/netcdfHeader.js';
import { readWithPython } from '../helpers/probeFiles.js';
import { temporaryFolder } from '../helpers/temporary.js';

const folder = temporaryFolder();

/** The file of `options` written and opened with the project's NetCDF-3 reader. */
function written(options, name = 'probes.nc') {
  const file = path.join(folder, name);
  fs.writeFileSync(file, probeNetcdf(options));
  return { file, netcdf: openNetcdf3(file) };
}

const float32 = (values) => Array.from(Float32Array.from(values));

test('the probes as CF NetCDF-3: dimensions, coordinates, series and profiles', () => {
  const options = probeExport();
  const { file, netcdf } = written(options);
  const header = netcdfHeader(file);
  try {
    assert.equal(netcdf.version, 1, header);
    assert.deepEqual(
      [...netcdf.dimensions],
      [
        ['probe', 2],
        ['time', 4],
        ['z', 4],
      ],
    );
    assert.equal(netcdf.attributes.Conventions, 'CF-1.8');
    assert.equal(netcdf.attributes.grid_crs, 'EPSG:25830');
    assert.deepEqual(Array.from(netcdf.read('probe')), [1, 2]);
    const time = netcdf.variables.get('time');
    assert.equal(time.attributes.units, 'seconds since 2019-03-06T10:00:00Z');
    assert.equal(time.attributes.calendar, 'standard');
    assert.deepEqual(Array.from(netcdf.read('time')), [0, 30, 60, 90]);
    const z = netcdf.variables.get('z');
    assert.deepEqual([z.attributes.units, z.attributes.positive], ['m', 'up']);
    assert.deepEqual(Array.from(netcdf.read('z')), [1, 3.5, 8, 15]);
    // the voxels' centres: (1, 2, 2) and (3, 0, 2) of 4 m cells, layer 2 at 8 m
    assert.deepEqual(Array.from(netcdf.read('probe_x')), [6, 14]);
    assert.deepEqual(Array.from(netcdf.read('probe_y')), [10, 2]);
    assert.deepEqual(Array.from(netcdf.read('probe_z')), [8, 8]);
    assert.deepEqual(Array.from(netcdf.read('probe_easting')), [440006, 440014]);
    assert.deepEqual(Array.from(netcdf.read('probe_northing')), [4474010, 4474002]);
    assert.equal(netcdf.variables.get('probe_easting').attributes.crs, 'EPSG:25830');
    assert.deepEqual(Array.from(netcdf.read('profile_time')), [60]);
    const series = netcdf.variables.get('temperature');
    assert.deepEqual(series.dimensions, ['probe', 'time']);
    assert.equal(series.attributes.units, 'K');
    assert.equal(series.attributes.long_name, 'air temperature');
    assert.equal(series.attributes._FillValue, Math.fround(FILL_FLOAT));
    assert.deepEqual(
      Array.from(netcdf.read('temperature')),
      float32(options.probes.flatMap((probe) => probe.series)),
    );
    const profile = netcdf.variables.get('temperature_profile');
    assert.deepEqual(profile.dimensions, ['probe', 'z']);
    const missing = (value) => (Number.isNaN(value) ? FILL_FLOAT : value);
    assert.deepEqual(
      Array.from(netcdf.read('temperature_profile')),
      float32(options.probes.flatMap((probe) => probe.columns[2].map(missing))),
    );
  } finally {
    netcdf.close();
  }
});

test('without a start time, time is in seconds; without a CRS, no map coordinates', () => {
  const { netcdf } = written(probeExport({ startTime: null, crs: null }), 'plain.nc');
  try {
    assert.equal(netcdf.variables.get('time').attributes.units, 's');
    assert.equal(netcdf.variables.get('time').attributes.standard_name, undefined);
    assert.equal(netcdf.variables.has('probe_easting'), false);
    assert.equal(netcdf.attributes.grid_crs, undefined);
  } finally {
    netcdf.close();
  }
});

test('xarray opens the file as it is', (t) => {
  const options = probeExport();
  const csv = path.join(folder, 'probes.csv');
  fs.writeFileSync(csv, probeTable(options));
  const { file } = written(options, 'xarray.nc');
  const { skip, read } = readWithPython(csv, file);
  if (skip) return t.skip(skip);
  assert.deepEqual(read.dims, { probe: 2, time: 4, z: 4 });
  assert.deepEqual(read.data, ['temperature', 'temperature_profile']);
  for (const name of ['probe_x', 'probe_y', 'probe_z', 'probe_easting', 'profile_time'])
    assert.ok(read.coords.includes(name), `${name} in ${read.coords}`);
  // the times decoded as dates, in UTC
  assert.deepEqual(
    read.time.map((date) => date.slice(0, 19)),
    ['10:00:00', '10:00:30', '10:01:00', '10:01:30'].map((clock) => `2019-03-06T${clock}`),
  );
  assert.deepEqual(read.z, [1, 3.5, 8, 15]);
  // the fill value read as missing
  assert.deepEqual(
    read.series.temperature_profile.slice(4, 6),
    [null, null],
    'the building in the profile',
  );
  assert.ok(
    Math.abs(read.series.temperature[0] - options.probes[0].series[0]) < 1e-4,
    `${read.series.temperature[0]}`,
  );
});
