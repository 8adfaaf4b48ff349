// Fuzzing the converter's inputs: corrupted variants (truncated, bytes flipped at seeded-random
// offsets, numbers made extreme) of each kind of file it reads, real ones from ../shared/data and
// generated ones, each converted by the CLI as a user would. Every variant must end in exit 1
// with one "error:" line (after any warnings) and no stack trace, raw control byte or partial
// folder, or in exit 0 with a valid dataset. Never a crash or a hang. The whole file keeps to a
// time budget: cases past it are skipped, saying so.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFile } from 'node:child_process';
import { SaxesParser } from 'saxes';
import { REPOSITORY, sharedData } from '../../helpers/sharedData.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { seededRandom } from '../../../src/shared/seededRandom.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { writePolygonShapefile } from '../../../tools/fixtures/shapefileWriter.js';
import { readDatasetJson } from '../../../tools/io/datasetReader.js';

const BUDGET_SECONDS = 50;
const CASE_TIMEOUT_MS = 30000;
const folder = temporaryFolder('canyon-fuzz-');
const started = performance.now();
const random = seededRandom(15);
const pick = (list) => list[Math.floor(random() * list.length)];

// ---- corruptions -------------------------------------------------------------------------

/** Cuts at the start, inside the header, in the middle and one byte short of the end. */
function truncations(bytes) {
  return [1, 64, Math.floor(bytes.length * 0.4), bytes.length - 1].map((at) => ({
    how: `truncated at ${at}`,
    bytes: bytes.subarray(0, Math.min(at, bytes.length - 1)),
  }));
}

/** Copies with `count` bytes XORed with a non-zero byte, anywhere or within the first 512. */
function flips(bytes, variants, count, within = bytes.length) {
  return Array.from({ length: variants }, () => {
    const copy = Buffer.from(bytes);
    const offsets = Array.from({ length: count }, () =>
      Math.floor(random() * Math.min(within, copy.length)),
    );
    for (const at of offsets) copy[at] ^= 1 + Math.floor(random() * 255);
    return { how: `bytes flipped at ${offsets.join(',')}`, bytes: copy };
  });
}

const EXTREMES = ['1e999', '-1e999', 'NaN', '1e39', '-1e39', '1e308', '99999999999999999999999'];

/** Text with a few numbers replaced by extreme ones (Inf as text, beyond float32, huge). */
function extremeNumbers(bytes, variants) {
  const text = bytes.toString('latin1');
  const numbers = [...text.matchAll(/-?\d+(\.\d+)?([eE][-+]?\d+)?/g)];
  return Array.from({ length: variants }, () => {
    let changed = text;
    const chosen = Array.from({ length: 3 }, () => pick(numbers)).sort((a, b) => b.index - a.index);
    const values = [];
    for (const match of chosen) {
      const value = pick(EXTREMES);
      values.push(value);
      changed =
        changed.slice(0, match.index) + value + changed.slice(match.index + match[0].length);
    }
    return { how: `numbers made ${values.join(', ')}`, bytes: Buffer.from(changed, 'latin1') };
  });
}

/** Binary numbers (8-byte doubles or 4-byte floats, at aligned offsets) made NaN, ±Inf or huge. */
function extremeBinary(bytes, variants, width) {
  const patterns =
    width === 8 ? [NaN, Infinity, -Infinity, 1e308, -1e300] : [NaN, Infinity, 3.4e38, -3.4e38];
  return Array.from({ length: variants }, () => {
    const copy = Buffer.from(bytes);
    const offsets = [];
    for (let n = 0; n < 6; n++) {
      const at = Math.floor((random() * (copy.length - 8)) / width) * width;
      const value = pick(patterns);
      if (width === 8) copy.writeDoubleLE(value, at);
      else copy.writeFloatBE(value, at);
      offsets.push(at);
    }
    return { how: `numbers made extreme at ${offsets.join(',')}`, bytes: copy };
  });
}

/** A classic NetCDF file with its first dimensions declared 2³¹ - 1 long, one per variant. */
function hugeDimensions(bytes) {
  // header: "CDF" version, numrecs, NC_DIMENSION, count, then each name (length, padded) and size
  const variants = [];
  let at = 16;
  for (let dimension = 0; dimension < Math.min(3, bytes.readUInt32BE(12)); dimension++) {
    const size = at + 4 + Math.ceil(bytes.readUInt32BE(at) / 4) * 4;
    const copy = Buffer.from(bytes);
    copy.writeUInt32BE(0x7fffffff, size);
    variants.push({ how: `dimension ${dimension} declared 2147483647 long`, bytes: copy });
    at = size + 4;
  }
  return variants;
}

// ---- the file kinds ----------------------------------------------------------------------

/**
 * Each kind: the files a case folder starts with (name → bytes), which of them the variants
 * corrupt, the corruptions, and the converter's arguments for a folder.
 */
function kinds() {
  const list = [];
  const shared = (relative) => sharedData(relative);

  const grid = { dimensions: [6, 5, 4], spacing: [2, 2, 3] };
  const values = Float32Array.from({ length: 120 }, (_, n) => (n % 7 === 3 ? NaN : 290 + n / 10));
  const dump = path.join(folder, 'generated.txt');
  writeEulagDump(dump, values, grid, { format: 'E15.7' });
  const eulag = fs.readFileSync(dump);
  list.push({
    kind: 'EULAG dump (generated)',
    files: { 'T_0.txt': eulag, 'T_1.txt': eulag },
    target: 'T_1.txt',
    variants: (bytes) => [
      ...truncations(bytes),
      ...flips(bytes, 4, 3),
      ...extremeNumbers(bytes, 4),
    ],
    args: (dir) => ['--var', `T=${dir}/T_*.txt`],
  });

  const slices = [0, 1, 2].map((n) => shared(`madrid-aqm/greyscale/res_4_Th.h.21.01.00${n}.png`));
  list.push({
    kind: 'PNG slices (madrid-aqm)',
    skip: slices.find((slice) => slice.skip)?.skip,
    files: () => Object.fromEntries(slices.map((s, n) => [`s${n}.png`, fs.readFileSync(s.file)])),
    target: 's1.png',
    variants: (bytes) => [...truncations(bytes), ...flips(bytes, 2, 4), ...flips(bytes, 2, 2, 64)],
    args: (dir) => ['--var', `T=${dir}/*.png`, '--range', 'T=298:313'],
  });

  const nyc = ['shp', 'shx', 'dbf', 'prj'].map((ext) => [
    ext,
    shared(`shapefile/nyc_lower_manhattan/buildings.${ext}`),
  ]);
  for (const target of ['shp', 'shx', 'dbf']) {
    list.push({
      kind: `shapefile .${target} (nyc_lower_manhattan)`,
      skip: nyc.find(([, s]) => s.skip)?.[1].skip,
      files: () => Object.fromEntries(nyc.map(([ext, s]) => [`b.${ext}`, fs.readFileSync(s.file)])),
      target: `b.${target}`,
      variants: (bytes) => [
        ...truncations(bytes).slice(target === 'shp' ? 0 : 1, 3),
        ...flips(bytes, 2, 3, 200),
        ...(target === 'shp'
          ? [
              ...flips(bytes, 1, 8),
              ...extremeBinary(bytes.subarray(100), 2, 8).map((v) => ({
                ...v,
                bytes: Buffer.concat([bytes.subarray(0, 100), v.bytes]),
              })),
            ]
          : []),
      ],
      args: (dir) => ['--buildings', `${dir}/b.shp`, '--height-unit', 'ft'],
    });
  }

  const district = path.join(folder, 'district');
  writePolygonShapefile(
    district,
    Array.from({ length: 6 }, (_, n) => ({
      rings: [
        [
          [n * 20, 0],
          [n * 20 + 12, 0],
          [n * 20 + 12, 15],
          [n * 20, 15],
        ],
      ],
      properties: { id: n + 1, height: 5 + n },
    })),
    [
      { name: 'id', type: 'N', length: 4 },
      { name: 'height', type: 'N', length: 4 },
    ],
  );
  list.push({
    kind: 'shapefile (generated)',
    files: Object.fromEntries(
      ['shp', 'shx', 'dbf'].map((ext) => [`d.${ext}`, fs.readFileSync(`${district}.${ext}`)]),
    ),
    target: 'd.shp',
    variants: (bytes) => [
      ...flips(bytes, 3, 2),
      ...extremeBinary(bytes.subarray(100), 3, 8).map((v) => ({
        ...v,
        bytes: Buffer.concat([bytes.subarray(0, 100), v.bytes]),
      })),
    ],
    args: (dir) => ['--buildings', `${dir}/d.shp`],
  });

  /** A kind of one shared file, copied into each case folder as `name`. */
  const oneFile = (kind, relative, name, variants, args, netcdf = false) => {
    const data = shared(relative);
    list.push({
      kind,
      netcdf,
      skip: data.skip,
      files: () => ({ [name]: fs.readFileSync(data.file) }),
      target: name,
      variants,
      args: (dir) => args(path.join(dir, name)),
    });
  };
  const textVariants = (flipped, extreme) => (bytes) => [
    ...truncations(bytes),
    ...flips(bytes, 3, flipped),
    ...extremeNumbers(bytes, extreme),
  ];
  oneFile(
    'CityGML (Berlin Moabit)',
    'citygml/Berlin_Moabit_1Bldg_v2.gml',
    'b.gml',
    textVariants(4, 3),
    (file) => ['--buildings', file],
  );
  oneFile(
    'CityJSON (Den Haag)',
    'cityjson/DH_01_subs.city.json',
    'c.json',
    textVariants(3, 5),
    (file) => ['--buildings', file],
  );
  oneFile(
    'NetCDF-3 (GFS)',
    'netcdf/GFS_test.nc3.nc',
    'g.nc',
    (bytes) => [
      ...truncations(bytes),
      ...flips(bytes, 4, 3, 2048),
      ...flips(bytes, 1, 50),
      ...extremeBinary(bytes, 2, 4),
      ...hugeDimensions(bytes),
    ],
    (file) => ['--var', `T=${file}:Temperature_isobaric`],
    true,
  );
  oneFile(
    'NetCDF-4 (WRF)',
    'netcdf/wrf_cropped.nc',
    'w.nc',
    (bytes) => [...truncations(bytes).slice(1), ...flips(bytes, 2, 3, 1024)],
    (file) => ['--var', `T=${file}:T`],
    true,
  );
  oneFile(
    'NetCDF-3 (PALM 4.0 chem_3d)',
    'palm/chem_3d.nc',
    'chem.nc',
    (bytes) => [
      truncations(bytes)[2],
      ...flips(bytes, 2, 3, 1024),
      ...hugeDimensions(bytes).slice(0, 1),
    ],
    (file) => ['--var', `pt=${file}:pt`],
    true,
  );
  oneFile(
    'PALM static driver (NetCDF-4 buildings)',
    'palm/urban_environment_static',
    'urban_environment_static',
    (bytes) => [truncations(bytes)[2], ...flips(bytes, 2, 3, 1024)],
    (file) => ['--buildings', file],
    true,
  );
  return list;
}

// ---- running and judging -----------------------------------------------------------------

function convert(args) {
  return new Promise((resolve) => {
    execFile(
      process.execPath,
      [path.join(REPOSITORY, 'tools/convert.js'), '--quiet', '--threads', '1', ...args],
      { encoding: 'utf8', timeout: CASE_TIMEOUT_MS, maxBuffer: 1 << 24 },
      (error, stdout, stderr) =>
        resolve({
          code: error ? (error.code ?? null) : 0,
          signal: error?.signal ?? null,
          stdout,
          stderr,
        }),
    );
  });
}

/** The verdict on one converted variant: exit 1 with one clear error, or a valid dataset. */
function judge(result, out) {
  assert.equal(result.signal, null, `killed by ${result.signal} (a hang?): ${result.stderr}`);
  const leftovers = fs.readdirSync(path.dirname(out)).filter((name) => name.startsWith('.out.'));
  assert.deepEqual(leftovers, [], 'a partial output folder was left behind');
  if (result.code === 0) {
    const dataset = readDatasetJson(out);
    for (const [name, variable] of Object.entries(dataset.variables ?? {})) {
      assert.ok(variable.range.every(Number.isFinite), `${name}: range ${variable.range}`);
      assert.ok(variable.range[0] <= variable.range[1], `${name}: range ${variable.range}`);
      for (const frame of variable.frames) assert.ok(fs.existsSync(path.join(out, frame)), frame);
    }
    if (dataset.buildings) {
      const parser = new SaxesParser();
      parser.on('error', (error) => assert.fail(`buildings.x3d is not XML: ${error.message}`));
      parser.write(fs.readFileSync(path.join(out, dataset.buildings), 'utf8')).close();
    }
    return;
  }
  assert.equal(result.code, 1, `exit ${result.code}: ${result.stderr}`);
  const lines = result.stderr.split('\n').filter((line) => line && !line.startsWith('warning: '));
  assert.match(lines[0] ?? '', /^error: /, result.stderr);
  assert.equal(lines.length, 1, `one error line, not:\n${result.stderr}`);
  assert.doesNotMatch(result.stderr, /^\s+at /m, 'a stack trace');
  // eslint-disable-next-line no-control-regex -- no raw control byte may reach the terminal
  assert.doesNotMatch(result.stderr, /[\x00-\x08\x0b-\x1f\x7f]/, 'raw control bytes');
}

/**
 * Every variant of every kind, the kinds taking turns, so that a budget spent on a loaded
 * machine leaves out a few of each kind rather than all of the last ones.
 */
function cases() {
  const perKind = [];
  const skipped = [];
  for (const kind of kinds()) {
    if (kind.skip) {
      skipped.push(kind);
      continue;
    }
    const files = typeof kind.files === 'function' ? kind.files() : kind.files;
    perKind.push(kind.variants(files[kind.target]).map((variant) => ({ kind, files, variant })));
  }
  const turns = [];
  for (let n = 0; perKind.some((list) => n < list.length); n++)
    for (const list of perKind) if (n < list.length) turns.push(list[n]);
  return { turns, skipped };
}

test(
  'fuzz: every corrupted input ends in a clear error or a valid dataset',
  { concurrency: 2 },
  async (t) => {
    const { turns, skipped } = cases();
    for (const kind of skipped) await t.test(kind.kind, { skip: kind.skip }, () => {});
    const runs = turns.map(({ kind, files, variant }, n) => {
      const name = `${kind.kind}: ${variant.how}`;
      const dir = path.join(folder, `case${n}`);
      return t.test(name, async (c) => {
        if ((performance.now() - started) / 1000 > BUDGET_SECONDS) {
          c.skip(`the ${BUDGET_SECONDS} s budget of the fuzz suite is spent`);
          return;
        }
        fs.mkdirSync(dir);
        for (const [file, bytes] of Object.entries(files))
          fs.writeFileSync(path.join(dir, file), file === kind.target ? variant.bytes : bytes);
        const out = path.join(dir, 'out');
        judge(await convert(['--out', out, ...kind.args(dir)]), out);
      });
    });
    await Promise.all(runs);
  },
);
