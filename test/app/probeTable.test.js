import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { probeTable } from '../../src/app/probeTable.js';
import { probeNetcdf } from '../../src/app/probeNetcdf.js';
import { decodeValue } from '../../src/shared/valueEncoding.js';
import { code, probeExport, RANGE } from '../helpers/probeExport.js';
import { readWithPython } from '../helpers/probeFiles.js';
import { temporaryFolder } from '../helpers/temporary.js';

const HEADER = 'probe,series,time,date,x,y,z,variable,value,units';

test('one long table: a row per value of each time series and profile', () => {
  const options = probeExport();
  const lines = probeTable(options).split('\n');
  assert.equal(lines.pop(), '', 'ends with a line end');
  assert.equal(lines[0], HEADER);
  const rows = lines.slice(1).map((line) => line.split(','));
  // two probes, four frames and four layers each
  assert.equal(rows.length, 2 * (4 + 4));
  for (const row of rows) assert.equal(row.length, 10, row.join(','));
  assert.deepEqual(rows[0], [
    '1',
    'time',
    '0',
    '2019-03-06T10:00:00Z',
    '6',
    '10',
    '8',
    'temperature',
    decodeValue(code(1, 2, 2, 0), RANGE).toFixed(3),
    'K',
  ]);
  // the profile at the frame shown (60 s), each layer at its height
  const profile = rows.filter(([probe, series]) => probe === '2' && series === 'profile');
  assert.deepEqual(
    profile.map((row) => [row[2], row[3], row[4], row[5], row[6]]),
    [1, 3.5, 8, 15].map((z) => ['60', '2019-03-06T10:01:00Z', '14', '2', String(z)]),
  );
  assert.deepEqual(
    profile.map((row) => row[8]),
    ['', '', ...[2, 3].map((k) => decodeValue(code(3, 0, k, 2), RANGE).toFixed(3))],
    'missing voxels are empty values',
  );
  // every value to the printed precision of its code's value
  rows.forEach(([probe, series, , , , , , , value]) => {
    if (value !== '') assert.match(value, /^\d+\.\d{3}$/, `${probe} ${series}`);
  });
});

test('without a start time there is no date column', () => {
  const lines = probeTable(probeExport({ startTime: null }))
    .trim()
    .split('\n');
  assert.equal(lines[0], 'probe,series,time,x,y,z,variable,value,units');
  lines.forEach((line) => assert.equal(line.split(',').length, 9, line));
});

test('pandas.read_csv reads it as one table', (t) => {
  const folder = temporaryFolder();
  const options = probeExport();
  const csv = path.join(folder, 'probes.csv');
  const nc = path.join(folder, 'probes.nc');
  fs.writeFileSync(csv, probeTable(options));
  fs.writeFileSync(nc, probeNetcdf(options));
  const { skip, read } = readWithPython(csv, nc);
  if (skip) return t.skip(skip);
  assert.deepEqual(read.columns, HEADER.split(','));
  assert.equal(read.rows, 16);
  assert.equal(read.valueKind, 'f', 'the values are numbers');
  assert.equal(read.missing, 2);
});
