// Conversions of the real files in ../shared/data (see its SOURCES.md); each test skips, saying
// why, when its file is absent.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { NetCDFReader } from 'netcdfjs';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { sharedData } from '../../helpers/sharedData.js';
import { readDatasetJson, readFrameCodes } from '../../../tools/io/datasetReader.js';
import { readPng } from '../../../tools/io/pngFile.js';
import { decodeValue, encodeValue, quantisationError } from '../../../src/shared/valueEncoding.js';

const folder = temporaryFolder();
const convert = (...args) => runTool('tools/convert.js', ['--quiet', ...args]);

const madrid = sharedData('madrid-aqm/greyscale');
test(
  'the Madrid slices become a dataset whose codes are the source values, encoded',
  { skip: madrid.skip },
  () => {
    const out = path.join(folder, 'madrid');
    const { code, stderr } = convert(
      '--out',
      out,
      '--var',
      `temperature=${madrid.file}/*.png`,
      '--range',
      'temperature=298:313',
      '--spacing',
      '4,4,4',
      '--units',
      'temperature=K',
    );
    assert.equal(code, 0, stderr);
    assert.equal(stderr, '');
    const dataset = readDatasetJson(out);
    assert.deepEqual(dataset.grid.dimensions, [250, 250, 25]);
    assert.deepEqual(dataset.grid.spacing, [4, 4, 4]);
    assert.deepEqual(dataset.variables.temperature.range, [298, 313]);
    const codes = readFrameCodes(out, dataset, 'temperature', 0);
    const slices = fs
      .readdirSync(madrid.file)
      .filter((name) => name.endsWith('.png'))
      .sort();
    assert.equal(slices.length, 25);
    let missing = 0;
    slices.forEach((name, k) => {
      const { rgba } = readPng(path.join(madrid.file, name));
      for (let n = 0; n < 250 * 250; n++) {
        const code = codes[n + 250 * 250 * k];
        if (rgba[4 * n + 3] === 0) {
          missing++;
          assert.equal(code, 0);
          continue;
        }
        const value = 298 + (rgba[4 * n] * 15) / 255;
        assert.equal(code, encodeValue(value, [298, 313]), `slice ${k} pixel ${n}`);
        assert.ok(
          Math.abs(decodeValue(code, [298, 313]) - value) <= quantisationError([298, 313]) + 1e-4,
        );
      }
    });
    assert.equal(missing, 22680);
  },
);

const gfs4 = sharedData('netcdf/GFS_test.nc');
const gfs3 = sharedData('netcdf/GFS_test.nc3.nc');
test(
  'GFS: the NetCDF-4 file and its NetCDF-3 copy give the same dataset',
  { skip: gfs4.skip || gfs3.skip },
  () => {
    const outs = [gfs4.file, gfs3.file].map((file, n) => {
      const out = path.join(folder, `gfs${n}`);
      const result = convert(
        '--out',
        out,
        '--name',
        'GFS',
        '--var',
        `temperature=${file}:Temperature_isobaric`,
        '--var',
        `u=${file}:u-component_of_wind_isobaric`,
        '--var',
        `v=${file}:v-component_of_wind_isobaric`,
        '--wind',
        'u,v',
      );
      assert.equal(result.code, 0, result.stderr);
      return out;
    });
    const [a, b] = outs.map(readDatasetJson);
    delete a.sources;
    delete b.sources;
    assert.deepEqual(a, b);
    assert.deepEqual(a.grid.dimensions, [101, 46, 26]);
    assert.equal(a.grid.crs, 'EPSG:4326');
    assert.equal(a.variables.temperature.units, 'K');
    assert.equal(a.variables.wind.units, 'm/s');
    assert.deepEqual(a.variables.wind.components, ['u', 'v']);
    for (const frame of [...a.variables.temperature.frames, ...a.variables.wind.frames]) {
      assert.ok(
        fs
          .readFileSync(path.join(outs[0], frame))
          .equals(fs.readFileSync(path.join(outs[1], frame))),
        frame,
      );
    }
  },
);

const wrf = sharedData('netcdf/ci_test_file.nc');
test(
  'WRF NetCDF-4: staggered U, V, W destaggered to the mass grid, units and ranges from the file',
  { skip: wrf.skip },
  async () => {
    const out = path.join(folder, 'wrf');
    const { code, stderr } = convert(
      '--out',
      out,
      '--var',
      `theta=${wrf.file}:theta`,
      '--var',
      `u=${wrf.file}:U`,
      '--var',
      `v=${wrf.file}:V`,
      '--var',
      `w=${wrf.file}:W`,
      '--wind',
      'u,v,w',
    );
    assert.equal(code, 0, stderr);
    const dataset = readDatasetJson(out);
    assert.deepEqual(dataset.grid.dimensions, [48, 48, 14]);
    assert.deepEqual(dataset.grid.spacing.slice(0, 2), [10000, 10000]);
    assert.deepEqual(dataset.times, [0, 10800, 21600, 32400]);
    assert.equal(dataset.startTime, '2005-08-28T12:00:00.000Z');
    assert.equal(dataset.variables.theta.units, 'K');
    assert.equal(dataset.variables.wind.units, 'm s-1');
    // ranges from the raw values, read independently of the converter
    const { default: h5wasm } = await import('h5wasm/node');
    await h5wasm.ready;
    const h5 = new h5wasm.File(wrf.file, 'r');
    const raw = (name) => h5.get(name).value;
    // theta is T + 300 K (T is θ − 300 K): interpolated per column onto the mean heights, it
    // stays within T + 300
    const t = raw('T');
    const [low, high] = dataset.variables.theta.range;
    assert.ok(low >= t.reduce((a, b) => Math.min(a, b)) + 300 - 1e-3, `${low}`);
    assert.ok(high <= t.reduce((a, b) => Math.max(a, b)) + 300 + 1e-3, `${high}`);
    assert.ok(low > 290, `${low}: θ in K, not the perturbation`);
    assert.equal(dataset.grid.levels.length, 14);
    assert.match(dataset.grid.crs, /^\+proj=merc /);
    const destaggeredExtent = (name, [nt, nzs, nys, nxs], axis) => {
      const data = raw(name);
      let extent = 0;
      const [nz, ny, nx] = [nzs - (axis === 'z'), nys - (axis === 'y'), nxs - (axis === 'x')];
      const index = (s, k, j, i) => i + nxs * (j + nys * (k + nzs * s));
      for (let s = 0; s < nt; s++)
        for (let k = 0; k < nz; k++)
          for (let j = 0; j < ny; j++)
            for (let i = 0; i < nx; i++) {
              const a = data[index(s, k, j, i)];
              const b = data[index(s, k + (axis === 'z'), j + (axis === 'y'), i + (axis === 'x'))];
              extent = Math.max(extent, Math.abs(Math.fround((a + b) / 2)));
            }
      return extent;
    };
    const extent = Math.max(
      destaggeredExtent('U', [4, 14, 48, 49], 'x'),
      destaggeredExtent('V', [4, 14, 49, 48], 'y'),
      destaggeredExtent('W', [4, 15, 48, 48], 'z'),
    );
    // interpolated in height, each column's values blend its own: never beyond the extent
    const [, top] = dataset.variables.wind.range;
    assert.ok(top <= extent + 1e-4 && top > 0.9 * extent, `${top} vs ${extent}`);
    h5.close();
  },
);

const metEm = sharedData('netcdf/met_em.d01.2005-08-28_12-00-00.nc');
test(
  'WRF met_em NetCDF-3: TT and staggered UU, VV convert with the units and range of the file',
  { skip: metEm.skip },
  () => {
    const out = path.join(folder, 'met_em');
    const { code, stderr } = convert(
      '--out',
      out,
      '--var',
      `temperature=${metEm.file}:TT`,
      '--var',
      `u=${metEm.file}:UU`,
      '--var',
      `v=${metEm.file}:VV`,
      '--wind',
      'u,v',
    );
    assert.equal(code, 0, stderr);
    const dataset = readDatasetJson(out);
    assert.deepEqual(dataset.grid.dimensions, [42, 42, 30]);
    assert.equal(dataset.variables.temperature.units, 'K');
    assert.equal(dataset.variables.wind.units, 'm s-1');
    const reader = new NetCDFReader(fs.readFileSync(metEm.file));
    const tt = reader.getDataVariable('TT').flat();
    const [low, high] = [tt.reduce((a, b) => Math.min(a, b)), tt.reduce((a, b) => Math.max(a, b))];
    assert.deepEqual(dataset.variables.temperature.range, [Math.fround(low), Math.fround(high)]);
    assert.equal(dataset.times.length, 1);
  },
);

test('a NetCDF variable that does not exist lists the ones there are', { skip: metEm.skip }, () => {
  const out = path.join(folder, 'met_em-bad');
  const { code, stderr } = convert('--out', out, '--var', `temperature=${metEm.file}:TEMP`);
  assert.equal(code, 1);
  assert.match(
    stderr,
    /no variable "TEMP"; the file has .*TT\(Time,num_metgrid_levels,south_north,west_east\)/,
  );
  assert.equal(fs.existsSync(out), false);
});
