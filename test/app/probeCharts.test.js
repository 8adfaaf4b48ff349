import test from 'node:test';
import assert from 'node:assert/strict';
import { profileChart, timeChart } from '../../src/app/probeCharts.js';
import { probeExport } from '../helpers/probeExport.js';

const tzDate = (date) => date;

test('the profile has height upright, from the ground up, and the value along the bottom', () => {
  const { options, data } = profileChart({ ...probeExport(), width: 300 });
  assert.deepEqual(options.scales.x, { time: false, ori: 1, dir: 1 });
  assert.equal(options.scales.y.ori, 0);
  assert.deepEqual(
    options.axes.map((axis) => [axis.side, axis.label]),
    [
      [3, 'height (m)'],
      [2, 'temperature (K)'],
    ],
  );
  assert.match(options.title, /temperature \(K\) against height \(m\), 2019-03-06 10:01:00 UTC/);
  assert.deepEqual(data[0], [1, 3.5, 8, 15]);
  assert.deepEqual(data[2].slice(0, 2), [null, null], 'gaps at the building');
});

test('the time series is in UTC with a start time, in seconds without', () => {
  const dated = timeChart({ ...probeExport(), width: 300, tzDate });
  assert.equal(dated.options.scales.x.time, true);
  assert.equal(dated.options.axes[0].label, 'time (UTC)');
  const start = Date.UTC(2019, 2, 6, 10) / 1000;
  assert.deepEqual(
    dated.data[0],
    [0, 30, 60, 90].map((t) => start + t),
  );
  assert.deepEqual(dated.options.axes[0].values(null, [start, start + 30, start + 86400]), [
    '10:00:00\n2019-03-06',
    '10:00:30',
    '10:00:00\n2019-03-07',
  ]);
  assert.equal(dated.options.series[0].value(null, start + 30), '2019-03-06 10:00:30');
  const plain = timeChart({ ...probeExport({ startTime: null }), width: 300, tzDate });
  assert.equal(plain.options.scales.x.time, false);
  assert.equal(plain.options.axes[0].label, 'time (s)');
  assert.deepEqual(plain.data[0], [0, 30, 60, 90]);
});
