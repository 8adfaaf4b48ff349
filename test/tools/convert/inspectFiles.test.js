// npm run convert -- --inspect FILE…: the report, and the convert command it suggests, which runs.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { runTool } from '../../helpers/runTool.js';
import { sharedData } from '../../helpers/sharedData.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { readDatasetJson } from '../../../tools/io/datasetReader.js';

const folder = temporaryFolder();

/** The suggested command's arguments after "npm run convert --", with OUT given. */
function suggested(stdout, out) {
  const line = /suggested: npm run convert -- (.*)/.exec(stdout)[1];
  return line.replace('--out OUT', `--out ${out}`).split(' ');
}

const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
test(
  '--inspect a PALM file: its grid, time, ghost level, fill, another grid; the suggestion converts',
  { skip: palm.skip },
  () => {
    const { code, stdout, stderr } = runTool('tools/convert.js', ['--inspect', palm.file]);
    assert.equal(code, 0, stderr);
    assert.match(stdout, /: netcdf \(netcdf-4\)\n {2}dimensions: time 6, zu_3d 62/);
    assert.match(stdout, /grid: 20×20×61 cells of 2×2×2, origin 3455249,5424815,4, crs none/);
    assert.match(stdout, /time: 6 step\(s\), 0 … 300\.055\d* s from 2019-03-06T10:00:00\.000Z/);
    assert.match(stdout, /note: .*zu_3d level 0 meters lies at the lowest face/);
    assert.match(stdout, /theta\(time, zu_3d, y, x\) K: fill -999999\n/);
    assert.match(
      stdout,
      /pcm_lad\(time, zpc_3d, y, x\) m2\/m3: fill -999999; on another grid: 20×20×5/,
    );
    const args = suggested(stdout, path.join(folder, 'palm'));
    assert.ok(args.includes('--wind') && args.includes('u,v,w'));
    assert.ok(!args.some((arg) => arg.endsWith(':pcm_lad')));
    const converted = runTool('tools/convert.js', ['--quiet', '--threads', '2', ...args]);
    assert.equal(converted.code, 0, converted.stderr);
    assert.deepEqual(readDatasetJson(path.join(folder, 'palm')).grid.spacing, [2, 2, 2]);
  },
);

const wrf = sharedData('netcdf/ci_test_file.nc');
test(
  '--inspect WRF: staggered U, V, W on the 3-D mass grid, Times left out',
  { skip: wrf.skip },
  () => {
    const { code, stdout } = runTool('tools/convert.js', ['--inspect', wrf.file]);
    assert.equal(code, 0);
    // dz the mean thickness of the layers from PH+PHB, the origin in the WRF Mercator projection
    assert.match(
      stdout,
      /grid: 48×48×14 cells of 10000×10000×433\.9\d*, origin -299998\.\d+,2479829\.\d+,0, crs \+proj=merc .*, 14 layers at 30\.305 … 5575\.332 m/,
    );
    assert.match(
      stdout,
      /U\(Time, bottom_top, south_north, west_east_stag\) m s-1: no fill value; staggered \(x on west_east_stag\), averaged onto the cells\n/,
    );
    assert.doesNotMatch(stdout, /Times\(/);
    assert.match(stdout, /suggested: .*--var T=.*:T .*--wind U,V,W$/m);
  },
);

test('--inspect a text dump, and nothing to inspect', () => {
  const dump = path.join(folder, 'T_0.txt');
  fs.writeFileSync(dump, '0 0 0 300\n');
  const { code, stdout } = runTool('tools/convert.js', ['--inspect', dump]);
  assert.equal(code, 0);
  assert.match(stdout, /T_0\.txt: eulag \(1 text dump\(s\)\); one unnamed variable/);
  const none = runTool('tools/convert.js', ['--inspect']);
  assert.equal(none.code, 1);
  assert.match(none.stderr, /^error: --inspect: name the files to inspect/);
});
