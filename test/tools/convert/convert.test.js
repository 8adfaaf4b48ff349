import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { readDatasetJson, readFrameCodes } from '../../../tools/io/datasetReader.js';
import { decodeValue, quantisationError } from '../../../src/shared/valueEncoding.js';
import { writePng } from '../../../tools/io/pngFile.js';

const folder = temporaryFolder();
const grid = { dimensions: [12, 10, 4], spacing: [4, 4, 4] };
const [nx, ny, nz] = grid.dimensions;

const field = (f) => {
  const values = new Float32Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) values[i + nx * (j + ny * k)] = f(i, j, k);
  return values;
};
const building = (i, j, k) => i >= 3 && i < 6 && j >= 4 && j < 7 && k < 2;
const temperature = (t) =>
  field((i, j, k) => (building(i, j, k) ? NaN : 300 + 0.3 * i + 0.2 * j - 0.5 * k + t));
const wind = (t, c) =>
  field((i, j, k) =>
    building(i, j, k) ? NaN : [Math.sin(i + t), Math.cos(j), 0.1 * k - 0.2][c] * 3,
  );

/** Two frames of temperature and u, v, w dumps in a folder of their own. */
function writeRun(name, options = {}) {
  const run = path.join(folder, name);
  fs.mkdirSync(run, { recursive: true });
  for (let t = 0; t < (options.frames ?? 2); t++) {
    writeEulagDump(path.join(run, `T_${t}.txt`), temperature(t), options.grid ?? grid, {
      format: t % 2 ? 'E15.7' : 'fixed',
    });
    for (const [c, component] of ['u', 'v', 'w'].entries()) {
      writeEulagDump(path.join(run, `${component}_${t}.txt`), wind(t, c), grid, {
        order: 'z-fastest',
        decimals: 5,
      });
    }
  }
  return run;
}

const convert = (...args) => runTool('tools/convert.js', args);

/** What an error must leave behind: no dataset, no partial folder beside it. */
function assertNothingWritten(out) {
  assert.equal(fs.existsSync(out), false, `${out} was written`);
  const leftovers = fs.readdirSync(path.dirname(out)).filter((name) => name.includes('.partial-'));
  assert.deepEqual(leftovers, []);
}

test('--help documents the command line', () => {
  const { code, stdout } = convert('--help');
  assert.equal(code, 0);
  for (const flag of [
    '--out',
    '--var',
    '--range',
    '--wind',
    '--missing',
    '--dt',
    '--crs',
    '--origin',
    '--spacing',
    '--name',
    '--quiet',
  ]) {
    assert.ok(stdout.includes(flag), flag);
  }
});

test('EULAG dumps become the contract dataset; decoded codes equal the source within half a step', () => {
  const run = writeRun('good');
  const out = path.join(folder, 'good-dataset');
  const { code, stdout, stderr } = convert(
    '--out',
    out,
    '--var',
    `temperature=${run}/T_*.txt`,
    '--var',
    `u=${run}/u_*.txt`,
    '--var',
    `v=${run}/v_*.txt`,
    '--var',
    `w=${run}/w_*.txt`,
    '--wind',
    'u,v,w',
    '--units',
    'temperature=K',
    '--units',
    'wind=m/s',
    '--dt',
    '60',
    '--crs',
    'EPSG:25830',
    '--origin',
    '440000,4474000,0',
    '--name',
    'test run',
  );
  assert.equal(code, 0, stderr);
  assert.match(stdout, /temperature: range 298\.5:306\.1/);
  const dataset = readDatasetJson(out);
  assert.equal(dataset.format, 'canyon-dataset');
  assert.equal(dataset.version, 1);
  assert.equal(dataset.name, 'test run');
  assert.deepEqual(dataset.grid, {
    dimensions: [12, 10, 4],
    spacing: [4, 4, 4],
    origin: [440000, 4474000, 0],
    crs: 'EPSG:25830',
  });
  assert.deepEqual(dataset.times, [0, 60]);
  assert.deepEqual(dataset.atlas, {
    numberOfSlices: 4,
    slicesOverX: 2,
    slicesOverY: 2,
    tileWidth: 12,
    tileHeight: 10,
    width: 24,
    height: 20,
  });
  const t = dataset.variables.temperature;
  assert.deepEqual([t.kind, t.units, t.encoding, t.missing], ['scalar', 'K', 'uint8', 0]);
  assert.deepEqual(t.frames, ['temperature/000.png', 'temperature/001.png']);
  const w = dataset.variables.wind;
  assert.deepEqual(
    [w.kind, w.units, w.encoding, w.components, w.missing],
    ['vector', 'm/s', 'rgb8', ['u', 'v', 'w'], [0, 0, 0]],
  );
  assert.equal(w.range[0], -w.range[1]);
  assert.equal(dataset.variables.u, undefined);
  for (let frame = 0; frame < 2; frame++) {
    const codes = readFrameCodes(out, dataset, 'temperature', frame);
    const source = temperature(frame);
    for (let n = 0; n < codes.length; n++) {
      if (Number.isNaN(source[n])) assert.equal(codes[n], 0);
      else
        assert.ok(
          Math.abs(decodeValue(codes[n], t.range) - source[n]) <= quantisationError(t.range) + 1e-4,
          `voxel ${n}`,
        );
    }
    const vectors = readFrameCodes(out, dataset, 'wind', frame);
    const components = [0, 1, 2].map((c) => wind(frame, c));
    for (let n = 0; n < codes.length; n++) {
      for (let c = 0; c < 3; c++) {
        if (Number.isNaN(components[c][n])) assert.equal(vectors[3 * n + c], 0);
        else
          assert.ok(
            Math.abs(decodeValue(vectors[3 * n + c], w.range) - components[c][n]) <=
              quantisationError(w.range) + 1e-4,
          );
      }
    }
  }
});

test('values outside --range are clamped, counted and reported', () => {
  const run = writeRun('clamp', { frames: 1 });
  const out = path.join(folder, 'clamp-dataset');
  const { code, stderr } = convert(
    '--out',
    out,
    '--var',
    `temperature=${run}/T_*.txt`,
    '--range',
    'temperature=300:302',
    '--quiet',
  );
  assert.equal(code, 0);
  const source = temperature(0).filter((v) => !Number.isNaN(v));
  const below = source.filter((v) => v < 300).length;
  const above = source.filter((v) => v > 302).length;
  assert.ok(below > 0 && above > 0);
  assert.match(
    stderr,
    new RegExp(
      `warning: temperature: ${below} value\\(s\\) below 300 and ${above} above 302 were clamped`,
    ),
  );
  assert.deepEqual(readDatasetJson(out).variables.temperature.clamped, { below, above });
});

test('bad input: exit 1, a message naming the file and the fix, nothing written', async (t) => {
  const run = writeRun('bad');
  const cases = {
    'a malformed line': () => {
      const file = path.join(run, 'broken_0.txt');
      fs.writeFileSync(
        file,
        fs
          .readFileSync(path.join(run, 'T_0.txt'), 'utf8')
          .replace(/\n10\.0 2\.0 2\.0 /, '\n10.0 2.0 2.0 x'),
      );
      return [[`--var`, `temperature=${file}`], new RegExp(`${file}:3: expected 4 numbers`)];
    },
    'files of one variable with different grids': () => {
      const other = path.join(run, 'other');
      fs.mkdirSync(other, { recursive: true });
      writeEulagDump(path.join(other, 'T_0.txt'), temperature(0), grid);
      writeEulagDump(
        path.join(other, 'T_1.txt'),
        field(() => 300),
        { dimensions: [12, 10, 4], spacing: [4, 4, 5] },
      );
      return [
        ['--var', `temperature=${other}/T_*.txt`],
        /T_1\.txt: grid 12×10×4 spacing 4,4,5 differs from its first frame .*all files of one variable must share one grid/,
      ];
    },
    'frames of different variables that do not match': () => {
      const small = path.join(run, 'small');
      fs.mkdirSync(small, { recursive: true });
      for (const t of [0, 1])
        writeEulagDump(path.join(small, `u_${t}.txt`), field(() => 1).subarray(0, 12 * 10 * 3), {
          dimensions: [12, 10, 3],
          spacing: [4, 4, 4],
        });
      return [
        ['--var', `temperature=${run}/T_*.txt`, '--var', `u=${small}/u_*.txt`],
        /u_0\.txt: grid 12×10×3 .* differs from temperature .*frames of all variables must match/,
      ];
    },
    'a different number of frames': () => [
      ['--var', `temperature=${run}/T_*.txt`, '--var', `u=${run}/u_0.txt`],
      /--var u: has 1 time step\(s\) but temperature has 2/,
    ],
    'an empty file': () => {
      const file = path.join(run, 'empty.txt');
      fs.writeFileSync(file, '');
      return [['--var', `temperature=${file}`], new RegExp(`${file}: the file is empty`)];
    },
    'a glob that matches nothing': () => [
      ['--var', `temperature=${run}/nothing_*.txt`],
      /no file matches; quote the glob/,
    ],
    'an unknown option': () => [
      ['--var', `temperature=${run}/T_*.txt`, '--frobnicate'],
      /Unknown option '--frobnicate'.*see --help/,
    ],
    'a bad range': () => [
      ['--var', `temperature=${run}/T_*.txt`, '--range', 'temperature=5:1'],
      /expected LO:HI with LO < HI/,
    ],
    'a wind component that is not a variable': () => [
      ['--var', `u=${run}/u_*.txt`, '--var', `v=${run}/v_*.txt`, '--wind', 'u,v,q'],
      /--wind: "q" is not one of the --var names/,
    ],
    'an unreadable PNG': () => {
      const slices = path.join(run, 'slices');
      fs.mkdirSync(slices, { recursive: true });
      fs.writeFileSync(path.join(slices, 's0.png'), 'garbage');
      return [
        ['--var', `temperature=${slices}/*.png`, '--range', 'temperature=0:1'],
        /s0\.png: unreadable PNG/,
      ];
    },
    'slices of different sizes': () => {
      const slices = path.join(run, 'sizes');
      fs.mkdirSync(slices, { recursive: true });
      writePng(path.join(slices, 's0.png'), new Uint8Array(4 * 3), 4, 3, 1);
      writePng(path.join(slices, 's1.png'), new Uint8Array(5 * 3), 5, 3, 1);
      return [
        ['--var', `temperature=${slices}/*.png`, '--range', 'temperature=0:1'],
        /s1\.png: slice is 5×3 but the first slice .* is 4×3/,
      ];
    },
  };
  for (const [name, make] of Object.entries(cases)) {
    await t.test(name, () => {
      const [args, message] = make();
      const out = path.join(folder, `bad-${name.replaceAll(' ', '-')}`);
      const { code, stderr } = convert('--out', out, ...args);
      assert.equal(code, 1, stderr);
      assert.match(stderr, /^error: /);
      assert.match(stderr, message);
      assertNothingWritten(out);
    });
  }
});

test('a failed conversion leaves an existing dataset untouched', () => {
  const run = writeRun('keep', { frames: 1 });
  const out = path.join(folder, 'keep-dataset');
  assert.equal(convert('--out', out, '--var', `temperature=${run}/T_*.txt`, '--quiet').code, 0);
  const before = fs.readFileSync(path.join(out, 'dataset.json'), 'utf8');
  fs.writeFileSync(path.join(run, 'T_1.txt'), '1 2 3\n');
  const { code } = convert('--out', out, '--var', `temperature=${run}/T_*.txt`);
  assert.equal(code, 1);
  assert.equal(fs.readFileSync(path.join(out, 'dataset.json'), 'utf8'), before);
  assert.deepEqual(fs.readdirSync(path.join(out, 'temperature')), ['000.png']);
});

test('--streamlines writes one X3D line set per frame, in the grid frame, listed in dataset.json', () => {
  const run = writeRun('streamlines');
  const out = path.join(folder, 'streamlines-dataset');
  const variables = ['u', 'v', 'w'].flatMap((c) => ['--var', `${c}=${run}/${c}_*.txt`]);
  const { code, stdout, stderr } = convert(
    '--out',
    out,
    ...variables,
    '--wind',
    'u,v,w',
    '--streamlines',
    '--seeding',
    'grid',
    '--seed-count',
    '40',
    '--separation',
    '2',
  );
  assert.equal(code, 0, stderr);
  assert.match(stdout, /streamlines: streamlines\/000\.x3d: \d+ lines from \d+ seeds/);
  const dataset = readDatasetJson(out);
  assert.deepEqual(dataset.streamlines, ['streamlines/000.x3d', 'streamlines/001.x3d']);
  const x3d = fs.readFileSync(path.join(out, dataset.streamlines[0]), 'utf8');
  assert.match(x3d, /<IndexedLineSet colorPerVertex='true' coordIndex='0 1 /);
  const points = /<Coordinate point='([^']*)'/
    .exec(x3d)[1]
    .split(', ')
    .map((p) => p.split(' ').map(Number));
  // metres from the grid origin: inside the 48 × 40 × 16 m box, never in the building block
  const size = grid.dimensions.map((n, a) => n * grid.spacing[a]);
  for (const point of points) {
    assert.ok(
      point.every((v, a) => v >= -1e-6 && v <= size[a] + 1e-6),
      `outside: ${point}`,
    );
    const [i, j, k] = point.map((v, a) => v / grid.spacing[a]);
    assert.ok(!(i > 3.5 && i < 5.5 && j > 4.5 && j < 6.5 && k < 1.5), `in the building: ${point}`);
  }
  const colours = /<Color color='([^']*)'/.exec(x3d)[1].split(', ');
  assert.equal(colours.length, points.length, 'a colour per vertex');
});

test('--streamlines without a wind vector, or with bad options, says what to give', () => {
  const run = writeRun('streamlines-bad', { frames: 1 });
  const scalar = convert(
    '--out',
    path.join(folder, 'no-wind'),
    '--var',
    `temperature=${run}/T_*.txt`,
    '--streamlines',
  );
  assert.equal(scalar.code, 1);
  assert.match(
    scalar.stderr,
    /--streamlines: the dataset has no wind vector; give its components with --wind U,V\[,W\]/,
  );
  assertNothingWritten(path.join(folder, 'no-wind'));
  const bad = convert(
    '--out',
    path.join(folder, 'x'),
    '--var',
    `u=${run}/u_*.txt`,
    '--streamlines',
    '--separation=-3',
  );
  assert.equal(bad.code, 1);
  assert.match(bad.stderr, /--separation: separation is -3; give a number > 0/);
});
