// Real PALM output (../shared/data/palm, see its SOURCES.md) converted by the command line: the
// physical positions (heights, spacing, origin, times) and the values at them, read back from the
// atlas and compared with the file read independently of the converter. Each test skips, saying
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
import { decodeValue, quantisationError } from '../../../src/shared/valueEncoding.js';
import { readHdf5 } from '../../helpers/hdf5File.js';

const folder = temporaryFolder();
const convert = (...args) => runTool('tools/convert.js', ['--threads', '2', ...args]);
const FILL = -999999;

/** The grid cell holding a height above the model origin: k, and how far its centre is off. */
function cellOfHeight(grid, originZ, height) {
  const k = (originZ + height - grid.origin[2]) / grid.spacing[2] - 0.5;
  return { k: Math.round(k), off: Math.abs(k - Math.round(k)) * grid.spacing[2] };
}

const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
test(
  'PALM theta: dz 2 m on zu_3d (ghost level dropped), origin from origin_x/y/z, startTime from the units, values at their heights',
  { skip: palm.skip },
  async () => {
    const out = path.join(folder, 'palm');
    const { code, stdout, stderr } = convert('--out', out, '--var', `theta=${palm.file}:theta`);
    assert.equal(code, 0, stderr);
    assert.match(stdout, /zu_3d level 0 meters lies at the lowest face.*dropped, dz 2/);
    const dataset = readDatasetJson(out);
    const file = await readHdf5(palm.file, ['theta', 'zu_3d', 'zw_3d', 'x', 'y', 'time']);
    const [nx, ny, nz] = [20, 20, 61];
    assert.deepEqual(dataset.grid.dimensions, [nx, ny, nz]);
    assert.deepEqual(dataset.grid.spacing, [2, 2, 2]);
    // the lowest face (zw_3d = 0) at origin_z = 4 m; x, y faces at 0 from origin_x, origin_y
    assert.deepEqual(dataset.grid.origin, [3455249, 5424815, 4]);
    assert.equal(dataset.startTime, '2019-03-06T10:00:00.000Z');
    assert.deepEqual(dataset.times, file.time);
    assert.equal(file.zw_3d[0], 0);
    const range = dataset.variables.theta.range;
    const frames = [0, 5];
    for (const t of frames) {
      const codes = readFrameCodes(out, dataset, 'theta', t);
      // level 0 of the file is the ghost level: all fill, and in no cell
      for (let n = 0; n < nx * ny; n++) assert.equal(file.theta[t * 62 * nx * ny + n], FILL);
      let compared = 0;
      for (let level = 1; level < 62; level++) {
        const { k, off } = cellOfHeight(dataset.grid, 4, file.zu_3d[level]);
        assert.ok(off < 1e-9, `zu_3d ${file.zu_3d[level]} is a cell centre (off by ${off})`);
        for (let j = 0; j < ny; j += 3)
          for (let i = 0; i < nx; i += 3) {
            // x, y centres at 1, 3, 5 … m: cell i holds x = 2i + 1
            assert.equal(dataset.grid.origin[0] + (i + 0.5) * 2, 3455249 + file.x[i]);
            assert.equal(dataset.grid.origin[1] + (j + 0.5) * 2, 5424815 + file.y[j]);
            const value = file.theta[i + nx * (j + ny * (level + 62 * t))];
            const codeAt = codes[i + nx * (j + ny * k)];
            if (value === FILL) {
              assert.equal(codeAt, 0, `(${i},${j},${k}) inside a building`);
              continue;
            }
            const error = Math.abs(decodeValue(codeAt, range) - value);
            assert.ok(
              error <= quantisationError(range) + 1e-4,
              `(${i},${j},${k}) t=${t}: ${error}`,
            );
            compared++;
          }
      }
      assert.ok(compared > 2000, `${compared} values compared`);
    }
  },
);

test(
  'PALM u, v, w with --wind convert together with theta on one grid',
  { skip: palm.skip },
  async () => {
    const out = path.join(folder, 'palm-wind');
    const vars = ['theta', 'u', 'v', 'w'].flatMap((name) => [
      '--var',
      `${name}=${palm.file}:${name}`,
    ]);
    const { code, stderr } = convert('--quiet', '--out', out, ...vars, '--wind', 'u,v,w');
    assert.equal(code, 0, stderr);
    const dataset = readDatasetJson(out);
    assert.deepEqual(dataset.grid.spacing, [2, 2, 2]);
    assert.deepEqual(dataset.variables.wind.components, ['u', 'v', 'w']);
    const file = await readHdf5(palm.file, ['u', 'v', 'w']);
    const codes = readFrameCodes(out, dataset, 'wind', 5);
    const range = dataset.variables.wind.range;
    // (i, j, k) of the grid is file level k + 1 (u, v, w interpolated to the centres by PALM)
    for (const [i, j, k] of [
      [0, 0, 0],
      [10, 3, 2],
      [19, 19, 60],
      [5, 15, 30],
    ]) {
      ['u', 'v', 'w'].forEach((name, c) => {
        const value = file[name][i + 20 * (j + 20 * (k + 1 + 62 * 5))];
        const decoded = decodeValue(codes[3 * (i + 20 * (j + 20 * k)) + c], range);
        if (value === FILL) assert.ok(Number.isNaN(decoded) || decoded === range[0]);
        else assert.ok(Math.abs(decoded - value) <= quantisationError(range) + 1e-4, name);
      });
    }
  },
);

const chem = sharedData('palm/chem_3d.nc');
test(
  'PALM 4.0 chem_3d.nc: "seconds" without an epoch gives the real times, zu_3d 0, 0.5, 1.5 … gives 1 m levels',
  { skip: chem.skip },
  () => {
    const out = path.join(folder, 'chem');
    const { code, stderr } = convert(
      '--quiet',
      '--out',
      out,
      '--var',
      `pt=${chem.file}:pt`,
      '--var',
      `o3=${chem.file}:kc_O3`,
      '--var',
      `no2=${chem.file}:kc_NO2`,
    );
    assert.equal(code, 0, stderr);
    const dataset = readDatasetJson(out);
    const reader = new NetCDFReader(fs.readFileSync(chem.file));
    const times = reader.getDataVariable('time');
    const zu = reader.getDataVariable('zu_3d');
    assert.deepEqual(dataset.times, times);
    assert.equal(dataset.times[1], 61.06);
    assert.equal(dataset.times.at(-1), 601.2819999999996);
    assert.equal(dataset.startTime, undefined);
    assert.deepEqual(dataset.grid.dimensions, [25, 25, 11]);
    assert.deepEqual(dataset.grid.spacing, [1, 1, 1]);
    assert.deepEqual(dataset.grid.origin, [0, 0, 0]);
    assert.deepEqual(dataset.variables.o3.units, 'ppm');
    // each cell centre is a zu_3d level above the ghost one, and holds its value
    const pt = reader.getDataVariable('pt').flat();
    const codes = readFrameCodes(out, dataset, 'pt', 10);
    const range = dataset.variables.pt.range;
    for (let k = 0; k < 11; k++) {
      assert.equal(dataset.grid.origin[2] + (k + 0.5) * dataset.grid.spacing[2], zu[k + 1]);
      for (const [i, j] of [
        [0, 0],
        [12, 7],
        [24, 24],
      ]) {
        const value = pt[i + 25 * (j + 25 * (k + 1 + 12 * 10))];
        const decoded = decodeValue(codes[i + 25 * (j + 25 * k)], range);
        assert.ok(Math.abs(decoded - value) <= quantisationError(range) + 1e-4, `(${i},${j},${k})`);
      }
    }
  },
);

test(
  'PALM theta --buildings mask: the 4 buildings stand on the ground with roofs at 10, 20, 30, 40 m',
  { skip: palm.skip },
  () => {
    const out = path.join(folder, 'palm-mask');
    const args = [
      '--quiet',
      '--out',
      out,
      '--var',
      `theta=${palm.file}:theta`,
      '--buildings',
      'mask',
    ];
    const { code, stderr } = convert(...args);
    assert.equal(code, 0, stderr);
    const dataset = readDatasetJson(out);
    assert.deepEqual(dataset.buildingsExtent, [0, 0, 0, 40, 40, 40]);
    // every vertex height of the blocks, in metres above the lowest face
    const x3d = fs.readFileSync(path.join(out, dataset.buildings), 'utf8');
    const heights = new Set();
    for (const [, points] of x3d.matchAll(/point='([^']*)'/g)) {
      const numbers = points
        .split(/[\s,]+/)
        .filter(Boolean)
        .map(Number);
      for (let n = 2; n < numbers.length; n += 3) heights.add(numbers[n]);
    }
    assert.deepEqual(
      [...heights].sort((a, b) => a - b),
      [0, 10, 20, 30, 40],
    );
  },
);
