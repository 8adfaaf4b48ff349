// npm run convert -- --inspect FILE…: the report, and the convert command it suggests, which runs:
// the usual fields only, a PALM run's static driver as its buildings, the driver itself reported
// as the model input it is, WRF's T as the perturbation it is, numbers without float noise.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { runTool } from '../../helpers/runTool.js';
import { sharedData } from '../../helpers/sharedData.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { readDatasetJson } from '../../../tools/io/datasetReader.js';
import { defaultVariable } from '../../../src/shared/usualFields.js';

const folder = temporaryFolder();

/** The suggested command's arguments after "npm run convert --", with OUT given. */
function suggested(stdout, out) {
  const line = /suggested: npm run convert -- (.*)/.exec(stdout)[1];
  return line.replace('--out OUT', `--out ${out}`).split(' ');
}

/** The variables a suggestion converts, NAME=FILE:VARIABLE → VARIABLE, in order. */
const sources = (args) =>
  args.filter((arg) => /=.*:/.test(arg)).map((arg) => arg.split(':').at(-1));

function inspect(...files) {
  const { code, stdout, stderr } = runTool('tools/convert.js', ['--inspect', ...files]);
  assert.equal(code, 0, stderr);
  return stdout;
}

const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const driver = sharedData('palm/urban_environment_static');
const cutCell = sharedData('palm/cut_cell_topography_static');
test(
  '--inspect a PALM file: grid, time, ghost level, fill, another grid; the usual fields and its driver convert',
  { skip: palm.skip || driver.skip },
  () => {
    const stdout = inspect(palm.file);
    assert.match(stdout, /: netcdf \(netcdf-4\)\n {2}dimensions: time 6, zu_3d 62/);
    assert.match(stdout, /grid: 20×20×61 cells of 2×2×2, origin 3455249,5424815,4, crs none/);
    // the last time as PALM meant it, not 300.0550000000021
    assert.match(stdout, /time: 6 step\(s\), 0 … 300\.055 s from 2019-03-06T10:00:00\.000Z/);
    assert.match(stdout, /note: .*zu_3d level 0 meters lies at the lowest face/);
    assert.match(stdout, /theta\(time, zu_3d, y, x\) K: fill -999999\n/);
    assert.match(
      stdout,
      /pcm_lad\(time, zpc_3d, y, x\) m2\/m3: fill -999999; on another grid: 20×20×5/,
    );
    const args = suggested(stdout, path.join(folder, 'palm'));
    assert.deepEqual(sources(args), ['theta', 'ta', 'u', 'v', 'w', 'q', 'e', 'p']);
    assert.ok(args.includes('--wind') && args.includes('u,v,w'));
    // the static driver beside it, found by its contents, is its buildings, not its data
    assert.equal(args[args.indexOf('--buildings') + 1], driver.file);
    assert.ok(!args.some((arg) => /urban_environment_static:/.test(arg)));
    // cut_cell_topography_static lies beside it too, on other columns: said, not suggested
    if (!cutCell.skip)
      assert.match(
        stdout,
        /note: cut_cell_topography_static beside it is a PALM static driver of other columns/,
      );
    const converted = runTool('tools/convert.js', ['--quiet', '--threads', '2', ...args]);
    assert.equal(converted.code, 0, converted.stderr);
    const dataset = readDatasetJson(path.join(folder, 'palm'));
    assert.deepEqual(dataset.grid.spacing, [2, 2, 2]);
    assert.deepEqual(dataset.buildingsExtent, [0, 0, 0, 40, 40, 40]);
    assert.equal(defaultVariable(dataset), 'theta');
  },
);

test(
  '--inspect a PALM static driver: model input, what it holds and how to use it, no variables',
  { skip: driver.skip || palm.skip },
  () => {
    const stdout = inspect(driver.file);
    assert.match(
      stdout,
      /urban_environment_static: PALM static driver \(netcdf-4\): model input, not model output\n/,
    );
    assert.match(
      stdout,
      /what: the input that gives a PALM run its terrain, building heights and ids, and surface types/,
    );
    assert.match(stdout, /dimensions: x 20, y 20, z 21, zlad 6, nsurface_fraction 3\n/);
    assert.match(
      stdout,
      /grid: 20×20 columns of 2×2 m, south-west corner 3455249,5424815, origin_z 0 m, crs none/,
    );
    assert.match(
      stdout,
      /buildings: 4 building\(s\), building_id 1 … 4, heights 10 … 40 m \(buildings_2d\), buildings_3d flags on 21 levels of z \(0 … 39 m\)\n/,
    );
    assert.match(stdout, /terrain: zt 4 m everywhere\n/);
    assert.match(
      stdout,
      /surfaces: building_type, pavement_type, soil_type, street_type, vegetation_type/,
    );
    assert.ok(stdout.includes(`its run's output beside it: ${palm.file} (the same columns)`));
    assert.ok(stdout.includes(`--var theta=${palm.file}:theta --buildings ${driver.file}`));
    // nothing of it offered as a variable to convert
    assert.doesNotMatch(stdout, /suggested:|--var (buildings|zt|building_id)/);
    // its buildings alone, as the report says
    const alone = /a dataset of its buildings only: npm run convert -- (.*)/.exec(stdout)[1];
    const out = path.join(folder, 'driver-alone');
    const args = alone.replace('--out OUT', `--out ${out}`).split(' ');
    const converted = runTool('tools/convert.js', ['--quiet', ...args]);
    assert.equal(converted.code, 0, converted.stderr);
    assert.deepEqual(readDatasetJson(out).buildingsExtent, [0, 0, 0, 40, 40, 40]);
  },
);

test(
  "--inspect cut_cell_topography_static: a real district's driver, its CRS, terrain and cut cells",
  { skip: cutCell.skip },
  () => {
    const stdout = inspect(cutCell.file);
    assert.match(stdout, /: PALM static driver \(netcdf-4\): model input, not model output\n/);
    assert.match(
      stdout,
      /grid: 40×40 columns of 1×1 m, south-west corner 456052\.4,5550398\.2, origin_z 232\.28 m, crs EPSG:32633, rotation 0°/,
    );
    assert.match(
      stdout,
      /buildings: 1 building\(s\), building_id 10, heights 7 … 13 m \(buildings_2d\)\n/,
    );
    assert.match(
      stdout,
      /terrain: zt -1 … 4 m \(buildings stand on its lowest; the terrain is not drawn yet\)/,
    );
    assert.match(stdout, /cut-cell topography: cct_\* \(not read by Canyon\)/);
    // no output of its run beside it: a placeholder for it
    assert.ok(stdout.includes(`--var theta=RUN_3d.000.nc:theta --buildings ${cutCell.file}`));
    assert.doesNotMatch(stdout, /suggested:|_nc4_non_coord/);
  },
);

test(
  'a driver under any name goes with the output on its columns; one of other columns does not',
  { skip: palm.skip || driver.skip || cutCell.skip },
  () => {
    const run = path.join(folder, 'run');
    fs.mkdirSync(run);
    fs.symlinkSync(palm.file, path.join(run, 'city_3d.000.nc'));
    fs.symlinkSync(driver.file, path.join(run, 'INPUT_DRIVER'));
    fs.writeFileSync(path.join(run, 'city_p3d'), '&initialization_parameters nx = 19 /\n');
    const found = suggested(inspect(path.join(run, 'city_3d.000.nc')), 'x');
    assert.equal(found[found.indexOf('--buildings') + 1], path.join(run, 'INPUT_DRIVER'));
    const other = path.join(folder, 'other');
    fs.mkdirSync(other);
    fs.symlinkSync(palm.file, path.join(other, 'city_3d.000.nc'));
    fs.symlinkSync(cutCell.file, path.join(other, 'city_static'));
    const stdout = inspect(path.join(other, 'city_3d.000.nc'));
    assert.ok(!suggested(stdout, 'x').includes('--buildings'));
    assert.match(
      stdout,
      /note: city_static beside it is a PALM static driver of other columns \(40×40 columns of 1×1 m, this run 20×20 columns of 2×2 m\)/,
    );
  },
);

const wrf = sharedData('netcdf/ci_test_file.nc');
test(
  '--inspect WRF: staggered U, V, W on the 3-D mass grid, Times left out, T the perturbation',
  { skip: wrf.skip },
  () => {
    const stdout = inspect(wrf.file);
    // dz the mean thickness of the layers from PH+PHB, the origin in the WRF Mercator projection,
    // each without float noise
    assert.match(
      stdout,
      /grid: 48×48×14 cells of 10000×10000×433\.9046, origin -299998\.779,2479829\.118,0, crs \+proj=merc .*, 14 layers at 30\.305 … 5575\.332 m\n/,
    );
    assert.match(
      stdout,
      /U\(Time, bottom_top, south_north, west_east_stag\) m s-1 "x-wind component": no fill value; staggered \(x on west_east_stag\), averaged onto the cells\n/,
    );
    assert.match(
      stdout,
      /T\(Time, bottom_top, south_north, west_east\) K "perturbation potential temperature \(θ − 300 K\), as WRF writes T": no fill value\n/,
    );
    assert.doesNotMatch(stdout, /Times\(/);
    const args = suggested(stdout, 'x');
    assert.deepEqual(sources(args), ['theta', 'tk', 'U', 'V', 'W', 'QVAPOR', 'pressure']);
    assert.ok(args.includes('--wind') && args.includes('U,V,W'));
  },
);

const allVariables = sharedData('wrf/wrf_d01_allvars_cropped.nc');
test(
  '--inspect WRF with every variable: θ first, no cloud fraction, masks or 2-D fields; it converts',
  { skip: allVariables.skip },
  () => {
    const stdout = inspect(allVariables.file);
    assert.match(stdout, /cells of 30000×30000×584\.3747, origin -150000\.09,-119999\.407,0/);
    const args = suggested(stdout, path.join(folder, 'wrf'));
    assert.deepEqual(sources(args), ['theta', 'tk', 'U', 'V', 'W', 'QVAPOR', 'pressure']);
    assert.match(stdout, /\(the usual fields only: 16 other variable\(s\) on this grid above/);
    const converted = runTool('tools/convert.js', ['--quiet', '--threads', '2', ...args]);
    assert.equal(converted.code, 0, converted.stderr);
    const dataset = readDatasetJson(path.join(folder, 'wrf'));
    const [low, high] = dataset.variables.theta.range;
    assert.ok(low > 280 && high < 500, `θ ${low} … ${high} K`);
    assert.equal(defaultVariable(dataset), 'theta');
  },
);

test('--inspect a text dump, and nothing to inspect', () => {
  const dump = path.join(folder, 'T_0.txt');
  fs.writeFileSync(dump, '0 0 0 300\n');
  const stdout = inspect(dump);
  assert.match(stdout, /T_0\.txt: eulag \(1 text dump\(s\)\); one unnamed variable/);
  const none = runTool('tools/convert.js', ['--inspect']);
  assert.equal(none.code, 1);
  assert.match(none.stderr, /^error: --inspect: name the files to inspect/);
});
