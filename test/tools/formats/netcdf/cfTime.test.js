import test from 'node:test';
import assert from 'node:assert/strict';
import { parseDate, parseTimeUnits } from '../../../../tools/formats/netcdf/cfTime.js';

const iso = (text) => new Date(parseDate(text)).toISOString();

test('dates: PALM "+00", UTC, Z, offsets, WRF underscores, no zone meaning UTC', () => {
  assert.equal(iso('2019-03-06 10:00:00 +00'), '2019-03-06T10:00:00.000Z');
  assert.equal(iso('2019-03-06 10:00:00 UTC'), '2019-03-06T10:00:00.000Z');
  assert.equal(iso('2019-03-06T10:00:00Z'), '2019-03-06T10:00:00.000Z');
  assert.equal(iso('2019-03-06 12:00:00+02:00'), '2019-03-06T10:00:00.000Z');
  assert.equal(iso('2019-03-06 05:30:00 -0430'), '2019-03-06T10:00:00.000Z');
  assert.equal(iso('2005-08-28_12:00:00'), '2005-08-28T12:00:00.000Z');
  assert.equal(iso('2005-8-2 0:00:00'), '2005-08-02T00:00:00.000Z');
  assert.equal(iso('2005-08-28'), '2005-08-28T00:00:00.000Z');
  assert.equal(iso('0001-01-01 00:00:00'), '0001-01-01T00:00:00.000Z');
  assert.ok(Number.isNaN(parseDate('yesterday')));
});

test('time units with and without an epoch', () => {
  assert.deepEqual(parseTimeUnits('seconds'), { secondsPerUnit: 1, epoch: NaN });
  assert.deepEqual(parseTimeUnits('s'), { secondsPerUnit: 1, epoch: NaN });
  assert.deepEqual(parseTimeUnits('hours since 2019-03-06 10:00:00 +00'), {
    secondsPerUnit: 3600,
    epoch: Date.UTC(2019, 2, 6, 10),
  });
  assert.equal(parseTimeUnits(''), null);
  assert.equal(parseTimeUnits('K'), null);
});
