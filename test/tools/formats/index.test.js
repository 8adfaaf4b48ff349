// The format registry: files told apart by their first bytes, never by their names; in
// FILE:VARIABLE the file is the longest part before a ':' that exists.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { detectFormat, FORMATS, frameLabel } from '../../../tools/formats/index.js';
import { axis, writeNetcdfFile } from '../../helpers/netcdfRun.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { runTool } from '../../helpers/runTool.js';
import { sharedData } from '../../helpers/sharedData.js';
import { readDatasetJson } from '../../../tools/io/datasetReader.js';

const folder = temporaryFolder();
const convert = (...args) => runTool('tools/convert.js', ['--quiet', '--threads', '1', ...args]);
const detect = (bytes, file) => detectFormat(Buffer.from(bytes), file)?.name ?? null;

test('every format exports the registry interface', () => {
  for (const format of FORMATS) {
    for (const key of ['detect', 'open', 'variables', 'metadata', 'label', 'readFrame', 'close'])
      assert.equal(typeof format[key], 'function', `${format.name}.${key}`);
    assert.equal(typeof format.describes, 'string', `${format.name}.describes`);
  }
});

test('a file of no format is refused, converted or inspected, naming every format', () => {
  const file = path.join(folder, 'dump.txt.gz');
  fs.writeFileSync(file, Buffer.from([0x1f, 0x8b, 0x08, 0x00, 0, 0, 0, 0, 0, 3, 0x01, 0x02]));
  const converted = convert('--out', path.join(folder, 'gz'), '--var', `t=${file}`);
  assert.equal(converted.code, 1);
  const inspected = runTool('tools/convert.js', ['--inspect', file]);
  for (const output of [converted.stderr, inspected.stdout]) {
    assert.match(
      output,
      /dump\.txt\.gz: unknown format \(its first bytes match none Canyon knows\)/,
    );
    for (const format of FORMATS) assert.ok(output.includes(format.describes), format.name);
  }
});

test('every format labels its frames, printable', () => {
  const labels = {
    eulag: { kind: 'eulag', file: 'run/T_0.txt' },
    slices: { kind: 'slices', files: ['run/000/s0.png', 'run/000/s1.png'] },
    envimet: { kind: 'envimet', file: 'run/a.EDT', offset: 0 },
    netcdf: { kind: 'netcdf', description: { file: 'run/\u0007.nc', variable: 'T' }, t: 3 },
  };
  assert.deepEqual(Object.keys(labels).sort(), FORMATS.map((format) => format.name).sort());
  assert.deepEqual(Object.values(labels).map(frameLabel), [
    'run/T_0.txt',
    'run/000',
    'run/a.EDT',
    'run/\\x07.nc:T time step 3',
  ]);
});

test('detection by magic bytes: CDF 1, 2, 5, HDF5, PNG, text; names only explain broken files', () => {
  for (const version of [1, 2, 5])
    assert.equal(detect([0x43, 0x44, 0x46, version], 'run.txt'), 'netcdf');
  assert.equal(detect([0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a], 'a.png'), 'netcdf');
  assert.equal(detect([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'slice.nc'), 'slices');
  assert.equal(detect(Buffer.from('1.0 2.0 3.0 300.5\n'), 'dump.nc'), 'netcdf');
  assert.equal(detect(Buffer.from('1.0 2.0 3.0 300.5\n'), 'wrfout_d01'), 'eulag');
  assert.equal(detect([], 'empty.txt'), 'eulag');
  // a dump with a stray NUL is still text, for its reader to name the line
  assert.equal(detect(Buffer.from('1 2 3 4\n5 6 7 \0\n9 9 9 9\n'), 'dump.txt'), 'eulag');
  assert.equal(detect([0x1f, 0x8b, 0x08, 0x00], 'dump.txt.gz'), null);
});

function tinyNetcdf(file) {
  writeNetcdfFile(file, {
    axes: { y: axis([5, 15], { units: 'm' }), x: axis([5, 15, 25], { units: 'm' }) },
    variables: [
      {
        name: 'T',
        dimensions: ['y', 'x'],
        type: 'float',
        attributes: { units: 'K' },
        data: [1, 2, 3, 4, 5, 6],
      },
    ],
  });
}

test('a NetCDF file named with colons and no extension: FILE:VARIABLE by the longest existing prefix', () => {
  const file = path.join(folder, 'wrfout_d03_2018-07-19_10:00:00');
  tinyNetcdf(file);
  const out = path.join(folder, 'colons');
  const result = convert('--out', out, '--var', `t=${file}:T`);
  assert.equal(result.code, 0, result.stderr);
  const dataset = readDatasetJson(out);
  assert.deepEqual(dataset.grid.dimensions, [3, 2, 1]);
  assert.deepEqual(dataset.grid.spacing.slice(0, 2), [10, 10]);
  // without the variable: the NetCDF file's variables, not a text dump's error
  const bare = convert('--out', path.join(folder, 'bare'), '--var', `t=${file}`);
  assert.equal(bare.code, 1);
  assert.match(
    bare.stderr,
    /^error: --var t=.*: name the NetCDF variable as FILE:VARIABLE; .* has T\n$/,
  );
  const missing = convert('--out', path.join(folder, 'none'), '--var', `t=${file}x:T`);
  assert.match(missing.stderr, /no file matches \(nor is any part before a ":" a file\)/);
});

test('a text file named .nc is reported as no NetCDF; a variable on a text dump is refused', () => {
  const text = path.join(folder, 'dump.nc');
  fs.writeFileSync(text, '0 0 0 1\n');
  const named = convert('--out', path.join(folder, 'text-nc'), '--var', `t=${text}:T`);
  assert.equal(named.code, 1);
  assert.match(named.stderr, /dump\.nc: not a NetCDF file/);
  const dump = path.join(folder, 'dump.txt');
  fs.writeFileSync(dump, '0 0 0 1\n');
  const variable = convert('--out', path.join(folder, 'text-var'), '--var', `t=${dump}:T`);
  assert.match(variable.stderr, /dump\.txt \(eulag\) holds one unnamed variable; leave out ":T"/);
});

const wrf = sharedData('netcdf/ci_test_file.nc');
test(
  'real WRF output under its native name (a link: colons, no extension) converts',
  { skip: wrf.skip },
  () => {
    const link = path.join(folder, 'wrfout_d01_2005-08-28_12:00:00');
    fs.symlinkSync(wrf.file, link);
    const out = path.join(folder, 'wrf-native');
    const result = convert('--out', out, '--var', `theta=${link}:theta`);
    assert.equal(result.code, 0, result.stderr);
    const dataset = readDatasetJson(out);
    assert.deepEqual(dataset.grid.dimensions, [48, 48, 14]);
    assert.equal(dataset.startTime, '2005-08-28T12:00:00.000Z');
  },
);
