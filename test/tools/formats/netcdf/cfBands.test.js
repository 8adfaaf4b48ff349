import test from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openNetcdf } from '../../../../tools/formats/netcdf/netcdfFile.js';
import * as netcdf from '../../../../tools/formats/netcdf/index.js';
import {
  describeCfVariable,
  readCfBands,
  readCfFrame,
} from '../../../../tools/formats/netcdf/cfVariable.js';
import {
  PALM_VARIABLES,
  writePalmNetcdf3,
  writePalmNetcdf4,
} from '../../../../tools/bench/palmLikeFiles.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { axis, writeNetcdfFile } from '../../../helpers/netcdfRun.js';

const folder = temporaryFolder();
const GRID = { nx: 7, ny: 6, nz: 9, frames: 2 };
const FILES = {
  'netcdf-3': path.join(folder, 'palm3.nc'),
  'netcdf-4': path.join(folder, 'palm4.nc'),
};
writePalmNetcdf3(FILES['netcdf-3'], GRID);
await writePalmNetcdf4(FILES['netcdf-4'], GRID);

for (const [format, file] of Object.entries(FILES)) {
  test(`${format}: a range of one axis reads what the whole read holds there`, async () => {
    const nc = await openNetcdf(file);
    try {
      const whole = nc.read('theta', { 0: 1 });
      const cut = nc.read('theta', { 0: 1 }, { 1: [3, 7] });
      const level = GRID.nx * GRID.ny;
      assert.deepEqual(Array.from(cut), Array.from(whole.subarray(3 * level, 7 * level)));
      const rows = nc.read('u', { 0: 0, 1: 4 }, { 2: [1, 3] });
      const full = nc.read('u', { 0: 0, 1: 4 });
      assert.deepEqual(Array.from(rows), Array.from(full.subarray(GRID.nx, 3 * GRID.nx)));
    } finally {
      nc.close();
    }
  });

  test(`${format}: frames read in bands of levels equal the whole frame, staggered and flipped alike`, async () => {
    const files = await netcdf.open([file]);
    const nc = await openNetcdf(file);
    try {
      for (const { name } of PALM_VARIABLES) {
        const { description } = netcdf.metadata(files, name, {});
        const [nx, ny, nz] = description.grid.dimensions;
        // spy on the reads: a band takes only its levels (and the face above a staggered one)
        const read = nc.read.bind(nc);
        const spans = [];
        nc.read = (variable, fixed, ranges) => {
          spans.push(ranges[description.positions.z]);
          return read(variable, fixed, ranges);
        };
        for (let t = 0; t < GRID.frames; t++) {
          const whole = readCfFrame(nc, description, t);
          spans.length = 0;
          const bands = [];
          readCfBands(
            nc,
            description,
            t,
            (values, k0, k1) => bands.push({ values: Array.from(values), k0, k1 }),
            2 * 4 * nx * ny,
          );
          assert.deepEqual(
            bands.map(({ k0, k1 }) => [k0, k1]),
            [
              [0, 2],
              [2, 4],
              [4, 6],
              [6, 8],
              [8, 9],
            ].filter(([k0]) => k0 < nz),
            name,
          );
          assert.deepEqual(
            bands.flatMap((band) => band.values),
            Array.from(whole),
            `${name} t=${t}`,
          );
          for (const [first, end] of spans)
            assert.ok(end - first <= 3, `${name}: levels ${first}…${end}`);
        }
        nc.read = read;
      }
    } finally {
      nc.close();
      netcdf.close(files);
    }
  });
}

test('a flipped vertical axis (pressure levels, top first) reads the same in bands', async () => {
  const [nz, ny, nx] = [4, 3, 2];
  const data = Array.from({ length: nz * ny * nx }, (_, n) => 280 + n / 4);
  const file = writeNetcdfFile(path.join(folder, 'flipped.nc'), {
    axes: {
      lev: axis([500, 700, 850, 1000], { units: 'hPa', positive: 'down' }, 'float'),
      lat: axis([40.2, 40.1, 40.0], { units: 'degrees_north' }, 'float'),
      lon: axis([-3.7, -3.6], { units: 'degrees_east' }, 'float'),
    },
    variables: [{ name: 'theta', dimensions: ['lev', 'lat', 'lon'], type: 'float', data }],
  });
  const nc = await openNetcdf(file);
  try {
    const description = describeCfVariable(nc, 'theta');
    const whole = Array.from(readCfFrame(nc, description, 0));
    const bands = [];
    readCfBands(nc, description, 0, (values) => bands.push(...values), 4 * nx * ny);
    assert.deepEqual(bands, whole);
    // the top level and the northmost row, first in the file, are the last in voxel order
    assert.equal(whole.at(-1), data[nx - 1]);
  } finally {
    nc.close();
  }
});
