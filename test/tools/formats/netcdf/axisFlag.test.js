// --axis NAME=x|y|z|t for dimensions no convention names, as an ERA climatology's "month".
import test from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { axis, convert, writeNetcdfFile } from '../../../helpers/netcdfRun.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { readDatasetJson } from '../../../../tools/io/datasetReader.js';

const folder = temporaryFolder();

function monthlyFile() {
  const months = 12;
  const [ny, nx] = [3, 4];
  return writeNetcdfFile(path.join(folder, 'era_monthly.nc'), {
    axes: {
      month: months,
      latitude: axis([50, 50.25, 50.5], { units: 'degrees_north' }),
      longitude: axis([8, 8.25, 8.5, 8.75], { units: 'degrees_east' }),
    },
    variables: [
      {
        name: 't2m',
        dimensions: ['month', 'latitude', 'longitude'],
        type: 'float',
        attributes: { units: 'K' },
        data: Array.from({ length: months * ny * nx }, (_, n) => 280 + (n % 13)),
      },
    ],
  });
}

test('--axis names the axis of a dimension no convention covers', () => {
  const file = monthlyFile();
  const withFlags = (...flags) =>
    convert(path.join(folder, `out${flags.length}`), '--var', `t2m=${file}:t2m`, ...flags);
  const unknown = withFlags();
  assert.equal(unknown.code, 1);
  assert.match(unknown.stderr, /cannot tell which axis dimension "month" \(12\) is/);
  const given = withFlags('--axis', 'month=t');
  assert.equal(given.code, 0, given.stderr);
  const dataset = readDatasetJson(path.join(folder, 'out2'));
  assert.equal(dataset.times.length, 12);
  assert.deepEqual(dataset.grid.dimensions, [4, 3, 1]);
  const wrong = withFlags('--axis', 'season=t');
  assert.equal(wrong.code, 1);
  assert.match(
    wrong.stderr,
    /^error: --axis season=t: .* has no dimension "season" \(it has month, latitude, longitude\)/,
  );
  const bad = withFlags('--axis', 'month=w');
  assert.match(bad.stderr, /^error: --axis month=w: the axis is x, y, z or t/);
});
