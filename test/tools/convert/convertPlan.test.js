// The conversion's plan is made once from the command line: the dataset's name, the paths the
// output folder must not hold, the defaults, what the buildings' converter reads; and nothing
// to convert is refused before any folder is touched.
import test from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { checkNames, conversionPlan } from '../../../tools/convert/convertPlan.js';
import { parseConvertArguments } from '../../../tools/convert.js';

const planOf = (...args) => conversionPlan(parseConvertArguments(['--out', 'out/run1', ...args]));

test('the plan names the dataset after --out unless --name is given', () => {
  const plan = planOf('--var', 'T=dumps/T_*.txt');
  assert.equal(plan.name, 'run1');
  assert.equal(plan.nameGiven, false);
  const named = planOf('--var', 'T=dumps/T_*.txt', '--name', 'Campus');
  assert.equal(named.name, 'Campus');
  assert.equal(named.nameGiven, true);
});

test('the plan lists the paths read: the fixed part of a glob, a NetCDF file, the buildings', () => {
  const plan = planOf(
    '--var',
    'T=dumps/T_*.txt',
    '--var',
    'u=run.nc:u',
    '--buildings',
    'city.shp',
    '--height-field',
    'H',
  );
  assert.deepEqual(plan.inputPaths, [path.dirname('dumps/T_x'), 'run.nc', 'city.shp']);
  assert.deepEqual(plan.buildingSource, {
    buildings: 'city.shp',
    heightField: 'H',
    heightUnit: undefined,
    storeyHeight: undefined,
    crs: undefined,
  });
  assert.equal(planOf('--buildings', 'mask').inputPaths.length, 0);
});

test('the plan fills the defaults a caller may leave out', () => {
  const plan = conversionPlan({ out: 'x', variables: [{ name: 'T', source: 'a.nc:T' }] });
  assert.deepEqual(
    [plan.ranges, plan.units, plan.wind, plan.derived, plan.streamlines, plan.maskBuildings],
    [{}, {}, [], true, null, false],
  );
  assert.equal(
    conversionPlan({ out: 'x', variables: [], streamlines: {}, derived: false }).derived,
    false,
  );
});

test('nothing to convert is refused, and so are names the plan cannot hold', () => {
  assert.throws(() => planOf(), /nothing to convert/);
  assert.throws(() => checkNames(planOf('--var', 'T=a.nc:T', '--var', 'T=b.nc:T')), /given twice/);
  assert.throws(
    () => checkNames(planOf('--var', 'u=a.nc:u', '--var', 'v=a.nc:v', '--wind', 'u,w')),
    /"w" is not one of the --var names/,
  );
  assert.throws(
    () => checkNames(planOf('--var', 'T=a.nc:T', '--range', 'wind_speed=0:1')),
    /--range wind_speed=…: no variable/,
  );
  checkNames(
    planOf('--var', 'u=a.nc:u', '--var', 'v=a.nc:v', '--wind', 'u,v', '--range', 'wind_speed=0:1'),
  );
});
