// A glob of NetCDF files as one series of frames (PALM restart cycles, WRF one time per file):
// in the order of their time axes whatever their names, one grid, each time once.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { axis, writeNetcdfFile } from '../../../helpers/netcdfRun.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { runTool } from '../../../helpers/runTool.js';
import { readDatasetJson, readFrameCodes } from '../../../../tools/io/datasetReader.js';

const folder = temporaryFolder();
const convert = (...args) => runTool('tools/convert.js', ['--quiet', '--threads', '1', ...args]);

/** A PALM-like cycle: theta(time, zu_3d, y, x) = the time in minutes, everywhere. */
function cycle(file, times, { units = 'seconds', x = [1, 3, 5] } = {}) {
  const zu = [0, 1, 3, 5];
  const metres = { units: 'meters' };
  writeNetcdfFile(file, {
    axes: {
      time: axis(times, { units }),
      zu_3d: axis(zu, metres),
      y: axis([1, 3], metres),
      x: axis(x, metres),
    },
    attributes: { origin_time: '2019-03-06 10:00:00 +00' },
    variables: [
      {
        name: 'theta',
        dimensions: ['time', 'zu_3d', 'y', 'x'],
        type: 'float',
        data: times.flatMap((t) => new Array(zu.length * 2 * x.length).fill(t / 60)),
      },
    ],
  });
}

test('restart cycles named against their time order become frames in time order', () => {
  const run = path.join(folder, 'cycles');
  fs.mkdirSync(run);
  // natural order puts "a" first, but it holds the later times
  cycle(path.join(run, 'a.nc'), [240, 300]);
  cycle(path.join(run, 'b.nc'), [0, 60, 120]);
  const out = path.join(folder, 'cycles-out');
  const result = convert('--out', out, '--var', `theta=${run}/*.nc:theta`, '--range', 'theta=0:5');
  assert.equal(result.code, 0, result.stderr);
  const dataset = readDatasetJson(out);
  assert.deepEqual(dataset.times, [0, 60, 120, 240, 300]);
  assert.equal(dataset.startTime, '2019-03-06T10:00:00.000Z');
  assert.deepEqual(dataset.grid.spacing, [2, 2, 2]);
  assert.match(dataset.sources.theta, /^2 files \(.*b\.nc … .*a\.nc\):theta$/);
  // each frame holds its own minute: the codes of 0, 1, 2, 4, 5 on 0:5
  const codes = dataset.times.map((_, t) => readFrameCodes(out, dataset, 'theta', t)[0]);
  assert.deepEqual(codes, [1, 51.8, 102.6, 204.2, 255].map(Math.round));
});

test('files whose times overlap, or whose grids differ, are refused naming both', () => {
  const overlap = path.join(folder, 'overlap');
  fs.mkdirSync(overlap);
  cycle(path.join(overlap, 'a.nc'), [0, 60, 120]);
  cycle(path.join(overlap, 'b.nc'), [120, 180]);
  const first = convert('--out', path.join(folder, 'o1'), '--var', `t=${overlap}/*.nc:theta`);
  assert.equal(first.code, 1);
  assert.match(
    first.stderr,
    /^error: .*b\.nc: its time steps overlap those of .*a\.nc; give the files of one run/,
  );
  const grids = path.join(folder, 'grids');
  fs.mkdirSync(grids);
  cycle(path.join(grids, 'a.nc'), [0, 60]);
  cycle(path.join(grids, 'b.nc'), [120], { x: [1, 3, 5, 7] });
  const second = convert('--out', path.join(folder, 'o2'), '--var', `t=${grids}/*.nc:theta`);
  assert.equal(second.code, 1);
  assert.match(
    second.stderr,
    /b\.nc: "theta" has the grid 4×2×3 spacing 2,2,2 origin 0,0,0 but .*a\.nc has 3×2×3 spacing 2,2,2 origin 0,0,0; the files of a series must share one grid/,
  );
});

test('a series needs a time axis in every file', () => {
  const run = path.join(folder, 'untimed');
  fs.mkdirSync(run);
  cycle(path.join(run, 'a.nc'), [0, 60]);
  cycle(path.join(run, 'b.nc'), [120], { units: 'K' });
  const result = convert('--out', path.join(folder, 'o3'), '--var', `t=${run}/*.nc:theta`);
  assert.equal(result.code, 1);
  assert.match(
    result.stderr,
    /b\.nc: "theta" has no time axis; the files of a series are put in the order of theirs/,
  );
});
