// ENVI-met EDX/EDT: the real header of an ENVI-met v4 run (../shared/data/envimet), with an EDT
// body this test writes from it (the body itself is not public): the grid and its telescoping
// levels as the header gives them, each variable read at its offset, -999 as missing, and the
// conversion placing every value at its height.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {
  ENVIMET_GRID,
  ENVIMET_HEADER,
  envimetValue,
  writeEnvimetRun,
} from '../../helpers/envimetRun.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { convertOk, runTool } from '../../helpers/runTool.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { frameLabel } from '../../../tools/formats/index.js';
import * as envimet from '../../../tools/formats/envimet/index.js';
import { readDatasetJson, readFrameCodes } from '../../../tools/io/datasetReader.js';
import { decodeValue, quantisationError } from '../../../src/shared/valueEncoding.js';
import { heightToLayer } from '../../../src/shared/levels.js';

const header = ENVIMET_HEADER;
const folder = temporaryFolder();
const { nx: NX, ny: NY, nz: NZ, variables: VARIABLES } = ENVIMET_GRID;
const TEMPERATURE = 8; // "Air Temperature (°C)", the ninth name in the header
const value = envimetValue;
const writeRun = (name, options) => writeEnvimetRun(path.join(folder, name), options);

test(
  'the EDX header: grid, telescoping levels, variables, model time',
  { skip: header.skip },
  async () => {
    const edx = writeRun('header');
    const [head] = await envimet.open([edx]);
    assert.deepEqual(head.dimensions, [NX, NY, NZ]);
    // layers of 1, 1, 1.2, 1.44 … m: centres 0.5, 1.5, 2.6, 3.92 …
    assert.deepEqual(head.levels.slice(0, 4), [0.5, 1.5, 2.6, 3.92]);
    // the top two layers, 137.37 and 164.84 m thick: centres half of each apart
    assert.ok(Math.abs(head.levels[29] - head.levels[28] - (137.3707 + 164.84485) / 2) < 1e-3);
    assert.equal(head.variables.length, VARIABLES);
    assert.equal(head.variables[TEMPERATURE].short, 'Air Temperature');
    assert.equal(head.variables[TEMPERATURE].units, '°C');
    const meta = envimet.metadata([head], 'air temperature');
    assert.equal(meta.startTime, '2015-06-23T08:00:01.000Z');
    assert.deepEqual(meta.grid.spacing.slice(0, 2), [1, 1]);
    assert.match(meta.notes[0], /rotated by -4\.4°/);
    assert.throws(
      () => envimet.metadata([head], 'Air Temp'),
      /no variable "Air Temp"; it has "Objects"/,
    );
  },
);

test('a variable is read at its offset, -999 missing', { skip: header.skip }, async () => {
  const edx = writeRun('frame');
  const meta = envimet.metadata(await envimet.open([edx]), 'Air Temperature (°C)');
  const frame = await envimet.readFrame(meta.frames[0]);
  assert.equal(frame.values.length, NX * NY * NZ);
  for (const [i, j, k] of [
    [0, 0, 0],
    [99, 0, 7],
    [40, 77, 29],
  ])
    assert.ok(Math.abs(frame.values[i + NX * (j + NY * k)] - value(TEMPERATURE, i, j, k)) < 1e-4);
  assert.ok(Number.isNaN(frame.values[20 + NX * (30 + NY * 2)]));
  assert.equal(frame.missing, 6 * 6 * 6);
});

test('a truncated EDT body is refused naming both files', { skip: header.skip }, async () => {
  const edx = writeRun('truncated', { truncate: 4000 });
  await assert.rejects(
    envimet.open([edx]),
    /\.EDT: holds \d+ bytes, but its EDX header describes \d+; the EDT file is truncated/,
  );
});

test('ENVI-met output converts with each layer at its height', { skip: header.skip }, () => {
  const edx = writeRun('convert');
  const out = path.join(folder, 'dataset');
  convertOk(out, '--var', `temperature=${edx}:Air Temperature`);
  const dataset = readDatasetJson(out);
  assert.deepEqual(dataset.grid.dimensions, [NX, NY, NZ]);
  assert.equal(dataset.grid.levels.length, NZ);
  assert.deepEqual(dataset.grid.levels.slice(0, 3), [0.5, 1.5, 2.6]);
  assert.equal(dataset.variables.temperature.units, '°C');
  assert.equal(dataset.startTime, '2015-06-23T08:00:01.000Z');
  const codes = readFrameCodes(out, dataset, 'temperature', 0);
  const { range } = dataset.variables.temperature;
  for (const [i, j, height] of [
    [5, 5, 0.5],
    [60, 20, 3.92],
    [99, 99, dataset.grid.levels[20]],
  ]) {
    // the layer whose centre is at that height holds the value the model put there
    const k = Math.round(heightToLayer(dataset.grid.levels, height) - 0.5);
    const decoded = decodeValue(codes[i + NX * (j + NY * k)], range);
    assert.ok(Math.abs(decoded - value(TEMPERATURE, i, j, k)) <= quantisationError(range) + 1e-6);
  }
  assert.equal(codes[20 + NX * (30 + NY * 2)], 0);
});

test(
  'several output times as a glob with the variable: frames in time order',
  { skip: header.skip },
  () => {
    const run = path.dirname(writeRun('series'));
    // a second output an hour later (ENVI-met names each pair by its time)
    const later = path.join(run, 'NewSimulationGebaeude1_AT_09.00.01 23.06.2015.EDX');
    const first = path.join(run, path.basename(header.file));
    fs.writeFileSync(
      later,
      fs.readFileSync(first, 'latin1').replaceAll('08:00:01', '09:00:01'),
      'latin1',
    );
    fs.copyFileSync(first.replace(/\.EDX$/, '.EDT'), later.replace(/\.EDX$/, '.EDT'));
    const out = path.join(folder, 'series-dataset');
    convertOk(out, '--var', `wind_u=${run}/*.EDX:Flow u`);
    const dataset = readDatasetJson(out);
    assert.deepEqual(dataset.times, [0, 3600]);
    assert.equal(dataset.variables.wind_u.units, 'm/s');
  },
);

test(
  'buildings from the mask of uneven layers stand as tall as the layers they fill',
  { skip: header.skip },
  () => {
    const edx = writeRun('mask');
    const out = path.join(folder, 'mask-dataset');
    convertOk(out, '--var', `temperature=${edx}:Air Temperature`, '--buildings', 'mask');
    const dataset = readDatasetJson(out);
    // the -999 building fills layers 0..5: 1 + 1 + 1.2 + 1.44 + 1.728 + 2.0736 m
    const top = 1 + 1 + 1.2 + 1.44 + 1.728 + 2.0736;
    assert.ok(Math.abs(dataset.buildingsExtent[5] - top) < 0.01, `${dataset.buildingsExtent}`);
    assert.equal(dataset.buildingsCoverMissing, true);
  },
);

test(
  'a variable on another grid than an ENVI-met one is named, whichever comes first',
  { skip: header.skip },
  () => {
    const edx = writeRun('grids');
    const body = edx.replace(/\.EDX$/, '.EDT');
    const dump = path.join(folder, 'grids', 'u_0.txt');
    writeEulagDump(dump, new Float32Array(4 * 3 * 2).fill(1), {
      dimensions: [4, 3, 2],
      spacing: [2, 2, 2],
    });
    const convert = (...vars) =>
      runTool('tools/convert.js', ['--quiet', '--out', path.join(folder, 'grids-out'), ...vars]);
    const envimetFirst = convert('--var', `t=${edx}:Air Temperature`, '--var', `u=${dump}`);
    const dumpFirst = convert('--var', `u=${dump}`, '--var', `t=${edx}:Air Temperature`);
    for (const result of [envimetFirst, dumpFirst]) {
      assert.equal(result.code, 1);
      assert.doesNotMatch(result.stderr, /TypeError/);
    }
    const edt = body.replaceAll(/[.()]/g, '\\$&');
    assert.match(
      envimetFirst.stderr,
      new RegExp(
        `u_0\\.txt: grid 4×3×2 .* differs from t \\(${edt}\\): 100×100×30 .*frames of all variables must match`,
      ),
    );
    assert.match(
      dumpFirst.stderr,
      new RegExp(
        `^error: ${edt}: grid 100×100×30 .* differs from u \\(.*u_0\\.txt\\): 4×3×2 .*frames of all variables must match`,
      ),
    );
  },
);

// The converter's other message naming a frame, the worker's warning on values that are not
// finite, cannot come from ENVI-met (readFrame makes them missing); its label is this one.
test('an ENVI-met frame is named by its EDT body', { skip: header.skip }, async () => {
  const edx = writeRun('label');
  const meta = envimet.metadata(await envimet.open([edx]), 'Air Temperature');
  assert.equal(frameLabel(meta.frames[0]), edx.replace(/\.EDX$/, '.EDT'));
});
