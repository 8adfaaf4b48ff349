// The wind speed the converter derives from --wind: |v| from the components' float values, coded
// as a scalar over its own range (within half a code of the true magnitude, not of the codes'),
// missing wherever a component is; --no-derived leaves it out; the contract's derivedFrom key.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { convertOk, runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { readFrameCodes } from '../../../tools/io/datasetReader.js';
import { decodeValue, quantisationError } from '../../../src/shared/valueEncoding.js';
import { validateDataset } from '../../../src/shared/dataset/contract.js';

const folder = temporaryFolder();
const grid = { dimensions: [9, 7, 4], spacing: [4, 4, 4] };
const [nx, ny, nz] = grid.dimensions;
const FRAMES = 2;
const index = (i, j, k) => i + nx * (j + ny * k);
// a building where every component is missing, and voxels where only one of them is
const building = (i, j, k) => i >= 2 && i < 4 && j >= 3 && j < 5 && k < 2;
const onlyW = (i, j, k) => i === 7 && j === 1 && k === 3;
const onlyU = (i, j, k) => i === 0 && j === 6 && k === 0;
const component = (c, i, j, k, t) => {
  if (building(i, j, k) || (c === 2 && onlyW(i, j, k)) || (c === 0 && onlyU(i, j, k))) return NaN;
  const value = [2 + 0.7 * i + t, -1.5 + 0.4 * j * Math.cos(k + t), 0.2 * k - 0.3 * t][c];
  // as the dumps write it (four decimals), and the converter reads it (float32)
  return Math.fround(Math.round(value * 1e4) / 1e4);
};
const magnitude = (i, j, k, t, components = [0, 1, 2]) =>
  Math.hypot(...components.map((c) => component(c, i, j, k, t)));

/** u, v, w dumps of FRAMES frames in a folder of their own. */
function writeRun(name) {
  const run = path.join(folder, name);
  fs.mkdirSync(run, { recursive: true });
  for (let t = 0; t < FRAMES; t++)
    ['u', 'v', 'w'].forEach((letter, c) => {
      const values = new Float32Array(nx * ny * nz);
      for (let k = 0; k < nz; k++)
        for (let j = 0; j < ny; j++)
          for (let i = 0; i < nx; i++) values[index(i, j, k)] = component(c, i, j, k, t);
      writeEulagDump(path.join(run, `${letter}_${t}.txt`), values, grid);
    });
  return run;
}

const run = writeRun('run');
const windArguments = (components = ['u', 'v', 'w']) => [
  ...components.flatMap((c) => ['--var', `${c}=${run}/${c}_*.txt`]),
  '--wind',
  components.join(','),
  '--units',
  'wind=m/s',
];

test('--wind also writes wind_speed, the magnitude of the float components', () => {
  const out = path.join(folder, 'speed');
  const dataset = convertOk(out, ...windArguments());
  const speed = dataset.variables.wind_speed;
  assert.deepEqual(
    [speed.kind, speed.encoding, speed.missing, speed.units, speed.derivedFrom],
    ['scalar', 'uint8', 0, 'm/s', { vector: 'wind', quantity: 'speed' }],
  );
  assert.match(speed.longName, /wind speed \(derived from u, v, w\)/);
  assert.deepEqual(speed.frames, ['wind_speed/000.png', 'wind_speed/001.png']);
  assert.deepEqual(speed.clamped, { below: 0, above: 0 });
  assert.match(dataset.sources.wind_speed, /sqrt\(u² \+ v² \+ w²\)/);
  // its own range: the magnitudes' min and max, not the components' symmetric one
  const all = [];
  for (let t = 0; t < FRAMES; t++)
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) all.push(magnitude(i, j, k, t));
  const present = all.filter((value) => !Number.isNaN(value));
  assert.ok(Math.abs(speed.range[0] - Math.min(...present)) < 1e-5, `${speed.range}`);
  assert.ok(Math.abs(speed.range[1] - Math.max(...present)) < 1e-5, `${speed.range}`);
  for (let t = 0; t < FRAMES; t++) {
    const codes = readFrameCodes(out, dataset, 'wind_speed', t);
    assert.equal(codes.length, nx * ny * nz);
    for (const [i, j, k] of [
      [0, 0, 0],
      [8, 6, 3],
      [5, 2, 1],
      [1, 4, 2],
      [4, 3, 2],
    ]) {
      const decoded = decodeValue(codes[index(i, j, k)], speed.range);
      assert.ok(
        Math.abs(decoded - magnitude(i, j, k, t)) <= quantisationError(speed.range) + 1e-6,
        `frame ${t} voxel ${i},${j},${k}: ${decoded} against ${magnitude(i, j, k, t)}`,
      );
    }
    // missing wherever any component is: the building, and the voxels missing one component
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          const missing = building(i, j, k) || onlyW(i, j, k) || onlyU(i, j, k);
          assert.equal(codes[index(i, j, k)] === 0, missing, `frame ${t} voxel ${i},${j},${k}`);
        }
  }
});

test('two components, a --range of its own, and --no-derived', () => {
  const two = convertOk(
    path.join(folder, 'two'),
    ...windArguments(['u', 'v']),
    '--range',
    'wind_speed=0:20',
  );
  assert.deepEqual(two.variables.wind_speed.range, [0, 20]);
  assert.match(two.variables.wind_speed.longName, /derived from u, v\)/);
  const codes = readFrameCodes(path.join(folder, 'two'), two, 'wind_speed', 1);
  const expected = magnitude(5, 5, 3, 1, [0, 1]);
  assert.ok(
    Math.abs(decodeValue(codes[index(5, 5, 3)], [0, 20]) - expected) <=
      quantisationError([0, 20]) + 1e-6,
  );
  const none = convertOk(path.join(folder, 'none'), ...windArguments(), '--no-derived');
  assert.deepEqual(Object.keys(none.variables), ['wind']);
  assert.equal(none.sources.wind_speed, undefined);
});

test('a variable named wind_speed beside --wind is refused unless --no-derived', () => {
  const args = ['--quiet', '--out', path.join(folder, 'clash'), ...windArguments()];
  const clash = runTool('tools/convert.js', [...args, '--var', `wind_speed=${run}/u_*.txt`]);
  assert.equal(clash.code, 1);
  assert.match(
    clash.stderr,
    /--var wind_speed: the name is taken by the speed derived from --wind/,
  );
  const dataset = convertOk(
    path.join(folder, 'own'),
    ...windArguments(),
    '--var',
    `wind_speed=${run}/u_*.txt`,
    '--no-derived',
  );
  assert.equal(dataset.variables.wind_speed.derivedFrom, undefined);
});

test('the contract checks derivedFrom: a vector variable of the dataset, a known quantity', () => {
  const dataset = convertOk(path.join(folder, 'contract'), ...windArguments());
  const edited = (derivedFrom) => {
    const copy = structuredClone(dataset);
    copy.variables.wind_speed.derivedFrom = derivedFrom;
    return () => validateDataset(copy, 'edited.json');
  };
  assert.doesNotThrow(edited({ vector: 'wind', quantity: 'speed' }));
  assert.throws(
    edited({ vector: 'gust', quantity: 'speed' }),
    /edited\.json: "variables\.wind_speed\.derivedFrom\.vector" must be the name of a vector variable of the dataset \(wind\); found "gust"/,
  );
  assert.throws(
    edited({ vector: 'wind_speed', quantity: 'speed' }),
    /derivedFrom\.vector" must be the name of a vector variable/,
  );
  assert.throws(
    edited({ vector: 'wind', quantity: 'vorticity' }),
    /"variables\.wind_speed\.derivedFrom\.quantity" must be "speed"; found "vorticity"/,
  );
  assert.throws(edited('wind'), /derivedFrom" must be an object \{ vector, quantity \}/);
});
