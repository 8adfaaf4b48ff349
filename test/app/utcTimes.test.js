import test from 'node:test';
import assert from 'node:assert/strict';
import { secondsUnits, startMilliseconds, utcStamps } from '../../src/app/utcTimes.js';

test('times as UTC dates, all in one form', () => {
  const start = '2019-03-06T10:00:00.000Z';
  assert.equal(startMilliseconds(start), Date.UTC(2019, 2, 6, 10));
  assert.equal(startMilliseconds('not a date'), null);
  assert.equal(startMilliseconds(undefined), null);
  assert.deepEqual(utcStamps(start, [0, 30, 86400]), [
    '2019-03-06T10:00:00Z',
    '2019-03-06T10:00:30Z',
    '2019-03-07T10:00:00Z',
  ]);
  assert.deepEqual(utcStamps(start, [0, 0.5]), [
    '2019-03-06T10:00:00.000Z',
    '2019-03-06T10:00:00.500Z',
  ]);
  assert.equal(utcStamps(null, [0]), null);
  assert.equal(secondsUnits(start), 'seconds since 2019-03-06T10:00:00Z');
  assert.equal(secondsUnits(null), 's');
});
