// The README's "Opening your model's output" runs as written: every `npm run convert` example
// there, on ../shared/data where the model's output is public and on small runs written here
// where it is not (an ENVI-met body, a uDALES dump, EULAG dumps), each checked for what its text
// promises. A README that drifts from the converter fails here.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { REPOSITORY, SHARED_DATA } from './helpers/sharedData.js';
import { runTool } from './helpers/runTool.js';
import { temporaryFolder } from './helpers/temporary.js';
import { ENVIMET_HEADER, writeEnvimetRun } from './helpers/envimetRun.js';
import { writeUdalesRun } from './helpers/udalesRun.js';
import { writeEulagDump } from '../tools/fixtures/eulagWriter.js';
import { readDatasetJson } from '../tools/io/datasetReader.js';

const folder = temporaryFolder();

/** The examples of the README's section: { name: argv after `npm run convert --` }. */
function readmeExamples() {
  const readme = fs.readFileSync(path.join(REPOSITORY, 'README.md'), 'utf8');
  const start = readme.indexOf("## Opening your model's output");
  const section = readme.slice(start, readme.indexOf('\n## ', start + 1));
  const examples = {};
  for (const [, name, block] of section.matchAll(
    /<!-- example: ([\w-]+) -->\n\n((?: {4}.*\n)+)/g,
  )) {
    const command = block
      .split('\n')
      .map((line) => line.slice(4))
      .join('\n')
      .replace(/\\\n\s*/g, ' ')
      .trim();
    const words = shellWords(command);
    assert.deepEqual(words.slice(0, 4), ['npm', 'run', 'convert', '--'], `${name}: ${command}`);
    examples[name] = words.slice(4);
  }
  return examples;
}

/** Words of a command line as a POSIX shell splits them (quotes may start inside a word). */
function shellWords(command) {
  const words = [];
  let word = null;
  let quote = null;
  for (const character of command) {
    if (quote) {
      if (character === quote) quote = null;
      else word += character;
    } else if (character === "'" || character === '"') {
      quote = character;
      word ??= '';
    } else if (/\s/.test(character)) {
      if (word !== null) words.push(word);
      word = null;
    } else word = (word ?? '') + character;
  }
  if (word !== null) words.push(word);
  return words;
}

const examples = readmeExamples();

/** Runs an example in `cwd` with its --out in the test's folder; returns the dataset. */
function run(name, cwd = REPOSITORY) {
  const argv = examples[name].map((word) => word.replaceAll('../shared/data', SHARED_DATA));
  const at = argv.indexOf('--out');
  argv[at + 1] = path.join(folder, name);
  const { code, stderr } = runTool('tools/convert.js', ['--quiet', ...argv], { cwd });
  assert.equal(code, 0, `${name}: ${stderr}`);
  return readDatasetJson(path.join(folder, name));
}

const shared = (relative) =>
  fs.existsSync(path.join(SHARED_DATA, relative)) ? false : `needs ../shared/data/${relative}`;

test('the README has an example for every model', () => {
  assert.deepEqual(Object.keys(examples).sort(), [
    'envimet',
    'eulag',
    'palm',
    'palm-chemistry',
    'udales',
    'wrf',
  ]);
});

test(
  'README: PALM-4U with its static driver',
  { skip: shared('palm/urban_environment_static') },
  () => {
    const dataset = run('palm');
    assert.equal(dataset.grid.spacing[2], 2);
    assert.equal(dataset.startTime, '2019-03-06T10:00:00.000Z');
    assert.equal(dataset.variables.wind.kind, 'vector');
    assert.deepEqual(dataset.buildingsExtent, [0, 0, 0, 40, 40, 40]);
  },
);

test('README: PALM chemistry at its real times', { skip: shared('palm/chem_3d.nc') }, () => {
  const dataset = run('palm-chemistry');
  // (pt, PALM's potential temperature, gets its level anomaly by default)
  assert.deepEqual(Object.keys(dataset.variables), ['pt', 'o3', 'no2', 'pt_anomaly']);
  assert.ok(Math.abs(dataset.times[1] - 61.06) < 0.01, `${dataset.times}`);
});

test('README: WRF', { skip: shared('wrf/wrf_d01_allvars_cropped.nc') }, () => {
  const dataset = run('wrf');
  assert.equal(dataset.times.length, 4);
  assert.equal(dataset.variables.wind.components.length, 3);
});

test('README: ENVI-met', { skip: ENVIMET_HEADER.skip }, () => {
  const cwd = path.join(folder, 'envimet-cwd');
  writeEnvimetRun(path.join(cwd, 'my-envimet-run'));
  const dataset = run('envimet', cwd);
  assert.equal(dataset.grid.levels.length, 30);
  assert.equal(dataset.buildingsCoverMissing, true);
});

test('README: uDALES with STL buildings and --mask-buildings', () => {
  const cwd = path.join(folder, 'udales-cwd');
  writeUdalesRun(path.join(cwd, 'my-udales-run'));
  const dataset = run('udales', cwd);
  assert.deepEqual(dataset.grid.spacing, [2, 2, 2]);
  assert.deepEqual(dataset.times, [0, 60]);
  // the immersed boundary's zeros are masked: they neither show nor stretch the range
  assert.ok(dataset.variables.thl.range[0] > 299, `${dataset.variables.thl.range}`);
  assert.equal(dataset.buildingsCoverMissing, true);
});

test('README: EULAG dumps with streamlines', () => {
  const cwd = path.join(folder, 'eulag-cwd');
  const run_ = path.join(cwd, 'my-eulag-run');
  fs.mkdirSync(run_, { recursive: true });
  const grid = { dimensions: [16, 12, 6], spacing: [4, 4, 4] };
  const building = (n) =>
    n % 16 >= 5 && n % 16 < 9 && Math.floor(n / 16) % 12 < 4 && n < 16 * 12 * 3;
  const field = (f) => new Float32Array(16 * 12 * 6).map((_, n) => (building(n) ? NaN : f(n)));
  for (let t = 0; t < 2; t++)
    for (const [name, f] of [
      ['T', (n) => 300 + (n % 16) * 0.1 + t],
      ['U', () => 2],
      ['V', (n) => 0.3 * Math.sin(n)],
      ['W', () => 0],
    ])
      writeEulagDump(path.join(run_, `${name}_${t}.txt`), field(f), grid);
  const dataset = run('eulag', cwd);
  assert.equal(dataset.streamlines.length, 2);
  assert.equal(dataset.variables.temperature.units, 'K');
  assert.equal(dataset.buildingsCoverMissing, true);
});
