// The level anomaly the converter derives (tools/convert/derivedAnomaly.js): `<name>_anomaly`,
// each value less the mean of its level's valid cells in that frame, from the float values, over
// a range symmetric about 0, by default for θ, temperature and humidity, on demand for any scalar
// (--anomaly), never by default with --no-anomaly; `<name>_change` from --anomaly-from's frame;
// the contract's derivedFrom { variable, quantity }. On the real PALM and WRF files
// (../shared/data, see its SOURCES.md; each test skips, saying so, when its file is absent) and
// on small EULAG dumps.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { convertOk, runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { sharedData } from '../../helpers/sharedData.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { readFrameCodes } from '../../../tools/io/datasetReader.js';
import { openZarrArray } from '../../../src/shared/zarr/zarrArray.js';
import { decodeValue, quantisationError } from '../../../src/shared/valueEncoding.js';
import { validateDataset } from '../../../src/shared/dataset/contract.js';
import { readHdf5 } from '../../helpers/hdf5File.js';

const folder = temporaryFolder();
const FILL = -999999;

/** A values array of a dataset folder (values.zarr), read from the disk. */
function valuesArray(out, dataset, name) {
  const read = async (file) => (fs.existsSync(file) ? new Uint8Array(fs.readFileSync(file)) : null);
  return openZarrArray(path.join(out, dataset.variables[name].values), { read });
}

/** Per level k of `values(k, n)` (n over a level's nx·ny cells): the mean of the valid ones, NaN if none. */
function levelMeans(nz, cells, values) {
  return Array.from({ length: nz }, (_, k) => {
    let sum = 0;
    let count = 0;
    for (let n = 0; n < cells; n++) {
      const value = values(k, n);
      if (!Number.isNaN(value)) {
        sum += value;
        count++;
      }
    }
    return count > 0 ? sum / count : NaN;
  });
}

const palm = sharedData('palm/canyon_urban_nc4_3d.000.nc');
const staticDriver = sharedData('palm/urban_environment_static');
test(
  'PALM: theta_anomaly by default, θ less its level mean of valid cells, missing in the buildings',
  { skip: palm.skip || staticDriver.skip },
  async () => {
    const out = path.join(folder, 'palm');
    const vars = ['theta', 'u', 'v', 'w'].flatMap((name) => [
      '--var',
      `${name}=${palm.file}:${name}`,
    ]);
    const dataset = convertOk(out, ...vars, '--wind', 'u,v,w', '--buildings', staticDriver.file);
    const anomaly = dataset.variables.theta_anomaly;
    assert.deepEqual(
      [anomaly.kind, anomaly.units, anomaly.encoding, anomaly.derivedFrom],
      ['scalar', 'K', 'uint8', { variable: 'theta', quantity: 'level-anomaly' }],
    );
    assert.equal(anomaly.longName, 'theta anomaly (minus the horizontal mean of its level)');
    assert.match(dataset.sources.theta_anomaly, /theta − the mean of its level's valid cells/);
    assert.equal(anomaly.values, 'values.zarr/theta_anomaly');
    // symmetric about 0, so that 0 is the centre of code 128
    assert.equal(anomaly.range[0], -anomaly.range[1]);
    assert.equal(decodeValue(128, anomaly.range), 0);
    const file = await readHdf5(palm.file, ['theta']);
    const [nx, ny, nz] = dataset.grid.dimensions;
    const cells = nx * ny;
    // layer k is the file's level k + 1 (its ghost level dropped)
    const at = (t, k, n) => {
      const value = file.theta[n + cells * (k + 1 + 62 * t)];
      return value === FILL ? NaN : value;
    };
    const theta = await valuesArray(out, dataset, 'theta');
    const values = await valuesArray(out, dataset, 'theta_anomaly');
    // the heights of its layers are θ's
    assert.deepEqual(values.attributes['canyon:heights'], theta.attributes['canyon:heights']);
    let extent = 0;
    let inside = 0;
    for (let t = 0; t < dataset.times.length; t++) {
      const volume = await values.volume([t]);
      const means = levelMeans(nz, cells, (k, n) => at(t, k, n));
      for (let k = 0; k < nz; k++)
        for (let n = 0; n < cells; n++) {
          const value = at(t, k, n);
          const got = volume[n + cells * k];
          if (Number.isNaN(value)) {
            assert.ok(Number.isNaN(got), `t ${t} layer ${k} cell ${n}: missing in θ`);
            inside++;
            continue;
          }
          assert.ok(
            Math.abs(got - (value - means[k])) < 1e-4,
            `t ${t} (${n % nx},${Math.floor(n / nx)},${k}): ${got}`,
          );
          extent = Math.max(extent, Math.abs(value - means[k]));
        }
      // each level's anomalies average to 0
      for (const mean of levelMeans(nz, cells, (k, n) => volume[n + cells * k]))
        assert.ok(Math.abs(mean) < 1e-4, `t ${t}: a level's mean anomaly ${mean}`);
    }
    assert.ok(inside > 1000, `${inside} voxels inside the buildings`);
    // the range: the largest |anomaly| of any frame (the last frame's street air, ±1.9 K)
    assert.ok(Math.abs(anomaly.range[1] - extent) < 1e-4, `${anomaly.range} against ${extent}`);
    assert.ok(extent > 0.5, `${extent}`);
    // the codes, from the same floats: within half a code of the anomaly, 0 in the buildings
    const codes = readFrameCodes(out, dataset, 'theta_anomaly', 5);
    const floats = await values.volume([5]);
    for (let n = 0; n < codes.length; n += 7) {
      if (Number.isNaN(floats[n])) assert.equal(codes[n], 0);
      else
        assert.ok(
          Math.abs(decodeValue(codes[n], anomaly.range) - floats[n]) <=
            quantisationError(anomaly.range) + 1e-6,
        );
    }
  },
);

const wrf = sharedData('wrf/wrf_d01_allvars_cropped.nc');
test('WRF theta gets a theta_anomaly too, on its uneven layers', { skip: wrf.skip }, async () => {
  const out = path.join(folder, 'wrf');
  const dataset = convertOk(out, '--var', `theta=${wrf.file}:theta`);
  const anomaly = dataset.variables.theta_anomaly;
  assert.deepEqual(anomaly.derivedFrom, { variable: 'theta', quantity: 'level-anomaly' });
  assert.match(anomaly.longName, /^potential temperature .* anomaly \(minus the horizontal mean/);
  assert.equal(anomaly.range[0], -anomaly.range[1]);
  const [nx, ny, nz] = dataset.grid.dimensions;
  const theta = await (await valuesArray(out, dataset, 'theta')).volume([1]);
  const values = await (await valuesArray(out, dataset, 'theta_anomaly')).volume([1]);
  const means = levelMeans(nz, nx * ny, (k, n) => theta[n + nx * ny * k]);
  for (let n = 0; n < values.length; n += 5) {
    const expected = theta[n] - means[Math.floor(n / (nx * ny))];
    if (Number.isNaN(expected)) assert.ok(Number.isNaN(values[n]));
    else assert.ok(Math.abs(values[n] - expected) < 1e-3, `voxel ${n}: ${values[n]}`);
  }
});

// Small EULAG dumps: a temperature and a tracer, no2 (a text dump's anomalies only on demand:
// the default is NetCDF model output's), 9 × 7 × 4 cells, 3 frames, a building (missing) in the lowest two levels, and the
// top level all missing in frame 1.
const grid = { dimensions: [9, 7, 4], spacing: [4, 4, 4] };
const [nx, ny, nz] = grid.dimensions;
const FRAMES = 3;
const building = (i, j, k) => i >= 2 && i < 4 && j >= 3 && j < 5 && k < 2;
const voxel = (name, i, j, k, t) => {
  if (building(i, j, k) || (t === 1 && k === 3)) return NaN;
  const value =
    name === 'temperature'
      ? 295 + 0.8 * k + 0.3 * Math.sin(i + t) * Math.cos(j)
      : 40 - 6 * k + 2 * Math.cos(0.7 * i * (t + 1)) + 0.5 * j;
  // as the dumps write it (four decimals), and the converter reads it (float32)
  return Math.fround(Math.round(value * 1e4) / 1e4);
};
const run = path.join(folder, 'run');
fs.mkdirSync(run, { recursive: true });
for (let t = 0; t < FRAMES; t++)
  for (const [name, letter] of [
    ['temperature', 'T'],
    ['no2', 'N'],
    ['u', 'U'],
    ['v', 'V'],
  ]) {
    const values = new Float32Array(nx * ny * nz);
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++)
          values[i + nx * (j + ny * k)] =
            name === 'u' || name === 'v' ? 1 + i * 0.1 + t : voxel(name, i, j, k, t);
    writeEulagDump(path.join(run, `${letter}_${t}.txt`), values, grid);
  }
const dumps = [
  ['--var', `temperature=${run}/T_*.txt`, '--units', 'temperature=K'],
  ['--var', `no2=${run}/N_*.txt`, '--units', 'no2=ppb'],
].flat();
// the temperature's anomaly asked for, as PALM's θ has it by default
const scalars = [...dumps, '--anomaly', 'temperature'];

/** The anomaly of `name` at a voxel as the converter should compute it: float64 mean, float32. */
function expectedAnomaly(name, i, j, k, t) {
  const means = levelMeans(nz, nx * ny, (level, n) =>
    voxel(name, n % nx, Math.floor(n / nx), level, t),
  );
  return voxel(name, i, j, k, t) - means[k];
}

test('--anomaly NO2: a tracer on demand, beside the temperature', async () => {
  const out = path.join(folder, 'tracer');
  const dataset = convertOk(out, ...scalars, '--anomaly', 'no2');
  assert.deepEqual(Object.keys(dataset.variables), [
    'temperature',
    'no2',
    'temperature_anomaly',
    'no2_anomaly',
  ]);
  const anomaly = dataset.variables.no2_anomaly;
  assert.deepEqual(
    [anomaly.units, anomaly.longName, anomaly.derivedFrom],
    [
      'ppb',
      'no2 anomaly (minus the horizontal mean of its level)',
      { variable: 'no2', quantity: 'level-anomaly' },
    ],
  );
  const values = await valuesArray(out, dataset, 'no2_anomaly');
  let extent = 0;
  for (let t = 0; t < FRAMES; t++) {
    const volume = await values.volume([t]);
    const codes = readFrameCodes(out, dataset, 'no2_anomaly', t);
    for (let k = 0; k < nz; k++)
      for (let j = 0; j < ny; j++)
        for (let i = 0; i < nx; i++) {
          const n = i + nx * (j + ny * k);
          const expected = expectedAnomaly('no2', i, j, k, t);
          if (Number.isNaN(expected)) {
            // the building, and the level without a valid cell (frame 1's top): missing
            assert.ok(Number.isNaN(volume[n]), `t ${t} (${i},${j},${k}) missing`);
            assert.equal(codes[n], 0);
            continue;
          }
          assert.ok(Math.abs(volume[n] - expected) < 1e-5, `t ${t} (${i},${j},${k})`);
          extent = Math.max(extent, Math.abs(expected));
        }
  }
  assert.ok(Math.abs(anomaly.range[1] - extent) < 1e-5, `${anomaly.range} against ${extent}`);
  assert.equal(anomaly.range[0], -anomaly.range[1]);
  assert.equal(dataset.variables.temperature_anomaly.units, 'K');
});

test("a text dump's temperature has none by default; --anomaly makes those it names", () => {
  const none = convertOk(path.join(folder, 'none'), ...dumps);
  assert.deepEqual(Object.keys(none.variables), ['temperature', 'no2']);
  assert.equal(none.sources.temperature_anomaly, undefined);
  const named = convertOk(path.join(folder, 'named'), ...dumps, '--no-anomaly', '--anomaly', 'no2');
  assert.deepEqual(Object.keys(named.variables), ['temperature', 'no2', 'no2_anomaly']);
});

test('--anomaly-from FRAME: the change from that frame beside each anomaly, and --range', async () => {
  const out = path.join(folder, 'change');
  const dataset = convertOk(
    out,
    ...scalars,
    '--anomaly-from',
    '2',
    '--range',
    'temperature_anomaly=-1:1',
  );
  assert.deepEqual(dataset.variables.temperature_anomaly.range, [-1, 1]);
  const change = dataset.variables.temperature_change;
  assert.deepEqual(change.derivedFrom, { variable: 'temperature', quantity: 'change', frame: 2 });
  assert.match(change.longName, /^temperature change from frame 2, t = 60 s/);
  assert.equal(dataset.variables.no2_change, undefined);
  const values = await valuesArray(out, dataset, 'temperature_change');
  for (let t = 0; t < FRAMES; t++) {
    const volume = await values.volume([t]);
    for (const [i, j, k] of [
      [0, 0, 0],
      [8, 6, 3],
      [2, 3, 1],
      [5, 2, 2],
    ]) {
      const expected = voxel('temperature', i, j, k, t) - voxel('temperature', i, j, k, 2);
      const got = volume[i + nx * (j + ny * k)];
      if (Number.isNaN(expected)) assert.ok(Number.isNaN(got), `t ${t} (${i},${j},${k})`);
      else assert.ok(Math.abs(got - expected) < 1e-5, `t ${t} (${i},${j},${k}): ${got}`);
    }
  }
});

test('what --anomaly refuses, saying what to do; the wind speed has one on demand', () => {
  const wind = ['--var', `u=${run}/U_*.txt`, '--var', `v=${run}/V_*.txt`, '--wind', 'u,v'];
  const refused = (...args) => {
    const result = runTool('tools/convert.js', [
      '--quiet',
      '--out',
      path.join(folder, 'no'),
      ...(args.includes('--no-anomaly') ? dumps : scalars),
      ...args,
    ]);
    assert.equal(result.code, 1, result.stdout);
    return result.stderr;
  };
  assert.match(
    refused(...wind, '--anomaly', 'u'),
    /--anomaly temperature,u: "u" is a component of --wind u,v, not a scalar of the dataset; give some of temperature, no2, wind_speed/,
  );
  assert.match(
    refused('--anomaly', 'nope'),
    /--anomaly temperature,nope: "nope" is not one of the dataset's scalars/,
  );
  assert.match(
    refused('--var', `temperature_anomaly=${run}/N_*.txt`),
    /--var temperature_anomaly: the name is taken by the anomaly derived from temperature; name the variable otherwise, or leave temperature out of --anomaly/,
  );
  assert.match(refused('--anomaly-from', '3'), /--anomaly-from 3: the run has 3 frame\(s\), 0 … 2/);
  assert.match(refused('--anomaly-from', '1.5'), /--anomaly-from 1.5: not a valid number here/);
  assert.match(
    refused('--no-anomaly', '--anomaly-from', '0'),
    /--anomaly-from 0: no variable gets an anomaly/,
  );
  assert.match(
    refused('--range', 'u_anomaly=0:1'),
    /--range u_anomaly=…: no variable of that name/,
  );
  const speed = convertOk(path.join(folder, 'speed'), ...wind, '--anomaly', 'wind_speed');
  assert.deepEqual(speed.variables.wind_speed_anomaly.derivedFrom, {
    variable: 'wind_speed',
    quantity: 'level-anomaly',
  });
});

test('the contract checks derivedFrom { variable, quantity[, frame] }', () => {
  const dataset = convertOk(path.join(folder, 'contract'), ...scalars, '--anomaly-from', '0');
  const edited = (name, derivedFrom) => {
    const copy = structuredClone(dataset);
    copy.variables[name].derivedFrom = derivedFrom;
    return () => validateDataset(copy, 'edited.json');
  };
  const key = '"variables\\.temperature_anomaly\\.derivedFrom';
  assert.doesNotThrow(
    edited('temperature_anomaly', { variable: 'no2', quantity: 'level-anomaly' }),
  );
  assert.throws(
    edited('temperature_anomaly', { variable: 'theta', quantity: 'level-anomaly' }),
    new RegExp(
      `edited\\.json: ${key}\\.variable" must be the name of another scalar variable of the dataset \\(temperature, no2, temperature_change\\); found "theta"`,
    ),
  );
  assert.throws(
    edited('temperature_anomaly', { variable: 'temperature_anomaly', quantity: 'level-anomaly' }),
    /derivedFrom\.variable" must be the name of another scalar variable/,
  );
  assert.throws(
    edited('temperature_anomaly', { variable: 'temperature', quantity: 'mean' }),
    new RegExp(`${key}\\.quantity" must be "level-anomaly" or "change"; found "mean"`),
  );
  assert.throws(
    edited('temperature_anomaly', { variable: 'temperature', quantity: 'level-anomaly', frame: 0 }),
    /derivedFrom\.frame" must be nothing \(a change has one\)/,
  );
  assert.throws(
    edited('temperature_change', { variable: 'temperature', quantity: 'change', frame: 3 }),
    /"variables\.temperature_change\.derivedFrom\.frame" must be the frame the change is from, a whole number 0 … 2; found 3/,
  );
});
