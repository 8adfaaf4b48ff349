// The converter never destroys: --out must be new, empty or an earlier Canyon dataset; a folder
// holding an input is refused; re-converting keeps the files Canyon did not write; interrupted
// runs leave nothing, and what a dead run left is undone by the next.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { REPOSITORY } from '../../helpers/sharedData.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';
import { OutputFolder } from '../../../tools/io/OutputFolder.js';
import { readDatasetJson } from '../../../tools/io/datasetReader.js';
import { asciiStl, boxTriangles } from '../../helpers/stlWriter.js';

const folder = temporaryFolder();
const grid = { dimensions: [6, 5, 3], spacing: [2, 2, 2] };
const convert = (...args) => runTool('tools/convert.js', ['--quiet', ...args]);

/** `frames` EULAG dumps of a smooth temperature in a folder of their own. */
function writeDumps(name, frames = 2) {
  const run = path.join(folder, name);
  fs.mkdirSync(run, { recursive: true });
  // a building two cells tall in cells (1..2, 1..2)
  const building = (n) =>
    n % 6 >= 1 && n % 6 <= 2 && Math.floor(n / 6) % 5 >= 1 && Math.floor(n / 6) % 5 <= 2 && n < 60;
  const values = new Float32Array(6 * 5 * 3).map((_, n) =>
    building(n) ? NaN : 300 + (n % 7) * 0.1,
  );
  for (let t = 0; t < frames; t++)
    writeEulagDump(
      path.join(run, `T_${t}.txt`),
      values.map((v) => v + t),
      grid,
    );
  return run;
}

/** Every file below a folder with its bytes, to compare a folder before and after. */
function snapshot(root) {
  const files = {};
  const visit = (relative) => {
    for (const entry of fs.readdirSync(path.join(root, relative), { withFileTypes: true })) {
      const child = path.join(relative, entry.name);
      if (entry.isDirectory()) visit(child);
      else files[child] = fs.readFileSync(path.join(root, child)).toString('base64');
    }
  };
  visit('');
  return files;
}

/** Resolves once a conversion into `name` has made its partial folder (it is under way). */
async function untilPartial(name) {
  for (let n = 0; n < 600; n++) {
    if (fs.readdirSync(folder).some((entry) => entry.startsWith(`.${name}.partial-`))) return;
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  throw new Error(`no conversion into ${name} started within 30 s`);
}

const leftovers = () =>
  fs.readdirSync(folder).filter((name) => /\.(partial|previous)-\d+$/.test(name));

test('--out on a folder holding other files is refused before any work, and left byte-identical', () => {
  const run = writeDumps('refuse-run');
  const out = path.join(folder, 'thesis');
  fs.mkdirSync(path.join(out, 'docs'), { recursive: true });
  fs.writeFileSync(path.join(out, 'thesis.tex'), '\\documentclass{article}');
  fs.writeFileSync(path.join(out, 'docs', 'figure.pdf'), Buffer.from([1, 2, 3]));
  const before = snapshot(out);
  const { code, stderr } = convert('--out', out, '--var', `temperature=${run}/T_*.txt`);
  assert.equal(code, 1);
  assert.match(
    stderr,
    /^error: --out .*thesis: holds docs, thesis\.tex and no Canyon dataset\.json/,
  );
  assert.match(stderr, /nothing was changed/);
  assert.deepEqual(snapshot(out), before);
  assert.deepEqual(leftovers(), []);
});

test('--out on the folder of the input dumps is refused and the dumps stay', () => {
  const run = writeDumps('rawrun');
  const before = snapshot(run);
  const { code, stderr } = convert('--out', run, '--var', `temperature=${run}/T_*.txt`);
  assert.equal(code, 1);
  assert.match(stderr, /^error: --out /);
  assert.deepEqual(snapshot(run), before);
});

test('an earlier dataset holding an input is refused', () => {
  const out = path.join(folder, 'holds-input');
  const run = writeDumps('holds-input-run');
  assert.equal(convert('--out', out, '--var', `temperature=${run}/T_*.txt`).code, 0);
  fs.cpSync(run, path.join(out, 'dumps'), { recursive: true });
  const before = snapshot(out);
  const { code, stderr } = convert('--out', out, '--var', `temperature=${out}/dumps/T_*.txt`);
  assert.equal(code, 1);
  assert.match(stderr, /holds the input .*dumps/);
  assert.deepEqual(snapshot(out), before);
});

test('re-converting and adding buildings keep the files Canyon did not write, and drop its old frames', () => {
  const out = path.join(folder, 'kept');
  assert.equal(
    convert('--out', out, '--var', `temperature=${writeDumps('kept-3', 3)}/T_*.txt`).code,
    0,
  );
  fs.writeFileSync(path.join(out, 'NOTES.md'), 'my notes');
  fs.mkdirSync(path.join(out, 'docs'));
  fs.writeFileSync(path.join(out, 'docs', 'plan.txt'), 'plan');
  fs.writeFileSync(path.join(out, 'temperature', 'README.txt'), 'what these frames are');
  const run = writeDumps('kept-2', 2);
  const { code, stderr } = convert('--out', out, '--var', `temperature=${run}/T_*.txt`);
  assert.equal(code, 0, stderr);
  assert.equal(fs.readFileSync(path.join(out, 'NOTES.md'), 'utf8'), 'my notes');
  assert.equal(fs.readFileSync(path.join(out, 'docs', 'plan.txt'), 'utf8'), 'plan');
  assert.deepEqual(fs.readdirSync(path.join(out, 'temperature')).sort(), [
    '000.png',
    '001.png',
    'README.txt',
  ]);
  assert.equal(readDatasetJson(out).times.length, 2);
  // buildings alone, from the volume's own mask
  const buildings = convert('--out', out, '--buildings', 'mask');
  assert.equal(buildings.code, 0, buildings.stderr);
  assert.equal(fs.readFileSync(path.join(out, 'NOTES.md'), 'utf8'), 'my notes');
  assert.equal(
    fs.readFileSync(path.join(out, 'temperature', 'README.txt'), 'utf8'),
    'what these frames are',
  );
  assert.deepEqual(leftovers(), []);
});

test('a user file where the new dataset now writes is kept beside it as .kept', () => {
  const out = path.join(folder, 'collide');
  assert.equal(
    convert('--out', out, '--var', `temperature=${writeDumps('collide-1', 1)}/T_*.txt`).code,
    0,
  );
  fs.writeFileSync(path.join(out, 'temperature', '001.png'), 'not a frame');
  const { code, stderr } = runTool('tools/convert.js', [
    '--out',
    out,
    '--var',
    `temperature=${writeDumps('collide-2', 2)}/T_*.txt`,
  ]);
  assert.equal(code, 0, stderr);
  assert.match(stderr, /kept your temperature\/001\.png as temperature\/001\.png\.kept/);
  assert.equal(
    fs.readFileSync(path.join(out, 'temperature', '001.png.kept'), 'utf8'),
    'not a frame',
  );
});

test('--out / and a path through a file are refused with what to do', () => {
  const run = writeDumps('root-run', 1);
  const root = convert('--out', '/', '--var', `temperature=${run}/T_*.txt`);
  assert.equal(root.code, 1);
  assert.match(root.stderr, /^error: --out \/: is the root folder/);
  const file = path.join(folder, 'a-file');
  fs.writeFileSync(file, '');
  const through = convert(
    '--out',
    path.join(file, 'dataset'),
    '--var',
    `temperature=${run}/T_*.txt`,
  );
  assert.equal(through.code, 1);
  assert.match(through.stderr, /^error: --out .*: cannot write in .*a-file \(EEXIST|ENOTDIR/);
});

test('what a dead conversion left is undone by the next run on the same folder', () => {
  const out = path.join(folder, 'stale');
  fs.mkdirSync(path.dirname(out), { recursive: true });
  // a pid that is not running: beyond the kernel's largest
  const dead = 4194305;
  const partial = path.join(folder, `.stale.partial-${dead}`);
  fs.mkdirSync(partial);
  fs.writeFileSync(path.join(partial, 'dataset.json'), '{}');
  // an old dataset set aside, the new one never put in place
  const aside = path.join(folder, `.stale.previous-${dead}`);
  fs.mkdirSync(aside);
  fs.writeFileSync(
    aside + '/dataset.json',
    '{"format":"canyon-dataset","version":1,"variables":{},"times":[]}',
  );
  fs.writeFileSync(aside + '/NOTES.md', 'notes');
  const notes = [];
  const output = new OutputFolder(out, { warn: (line) => notes.push(line) });
  output.discard();
  assert.equal(fs.existsSync(partial), false);
  assert.equal(fs.existsSync(aside), false);
  assert.equal(fs.readFileSync(path.join(out, 'NOTES.md'), 'utf8'), 'notes');
  assert.equal(notes.length, 2, notes.join('\n'));
});

for (const [signal, exitCode] of [
  ['SIGINT', 130],
  ['SIGTERM', 143],
  ['SIGHUP', 129],
]) {
  test(`${signal} during a conversion leaves nothing partial and the dataset there intact`, async () => {
    const big = { dimensions: [250, 250, 25], spacing: [4, 4, 4] };
    const run = path.join(folder, `signal-${signal}`);
    fs.mkdirSync(run);
    const values = new Float32Array(250 * 250 * 25).fill(301.5);
    for (let t = 0; t < 6; t++)
      writeEulagDump(path.join(run, `T_${t}.txt`), values, big, { format: 'E15.7' });
    const out = path.join(folder, `signal-${signal}-dataset`);
    fs.mkdirSync(out);
    const precious = '{"format":"canyon-dataset","precious":true}';
    fs.writeFileSync(path.join(out, 'dataset.json'), precious);
    const child = spawn(
      process.execPath,
      [
        path.join(REPOSITORY, 'tools/convert.js'),
        '--out',
        out,
        '--var',
        `temperature=${run}/T_*.txt`,
      ],
      { stdio: 'pipe' },
    );
    let stderr = '';
    child.stderr.on('data', (chunk) => (stderr += chunk));
    // its handlers are set before it writes anything: signal once the partial folder is there
    await untilPartial(path.basename(out));
    child.kill(signal);
    const code = await new Promise((resolve) => child.on('exit', (exitCode) => resolve(exitCode)));
    assert.equal(code, exitCode, `the conversion ended before the signal: ${stderr}`);
    assert.match(stderr, new RegExp(`interrupted: nothing was written \\(${signal}\\)`));
    assert.equal(fs.readFileSync(path.join(out, 'dataset.json'), 'utf8'), precious);
    assert.deepEqual(leftovers(), []);
  });
}

test('buildings added twice to a buildings-only dataset replace the first', () => {
  const out = path.join(folder, 'buildings-twice');
  const stl = path.join(folder, 'twice.stl');
  fs.writeFileSync(stl, asciiStl(boxTriangles([0, 0, 0, 4, 4, 6])));
  for (let n = 0; n < 2; n++) {
    const { code, stderr } = convert('--out', out, '--buildings', stl);
    assert.equal(code, 0, stderr);
  }
  assert.deepEqual(readDatasetJson(out).buildingsExtent, [0, 0, 0, 4, 4, 6]);
});

test('a second converter on the same --out is refused, naming the first, and changes nothing', async () => {
  const big = { dimensions: [200, 200, 20], spacing: [4, 4, 4] };
  const run = path.join(folder, 'locked-run');
  fs.mkdirSync(run);
  const values = new Float32Array(200 * 200 * 20).fill(301.5);
  for (let t = 0; t < 4; t++)
    writeEulagDump(path.join(run, `T_${t}.txt`), values, big, { format: 'E15.7' });
  const out = path.join(folder, 'locked');
  const first = spawn(
    process.execPath,
    [
      path.join(REPOSITORY, 'tools/convert.js'),
      '--quiet',
      '--out',
      out,
      '--var',
      `t=${run}/T_*.txt`,
    ],
    { stdio: 'pipe' },
  );
  let stderr = '';
  first.stderr.on('data', (chunk) => (stderr += chunk));
  const exited = new Promise((resolve) => first.on('exit', resolve));
  await untilPartial('locked');
  const before = fs.readdirSync(folder).sort();
  const lock = JSON.parse(fs.readFileSync(path.join(folder, '.locked.lock'), 'utf8'));
  assert.equal(lock.pid, first.pid);
  const second = convert('--out', out, '--var', `temperature=${writeDumps('locked-2')}/T_*.txt`);
  assert.equal(second.code, 1);
  assert.match(
    second.stderr,
    new RegExp(
      `^error: --out .*locked: another conversion \\(process ${first.pid}, started .+\\) is writing it; wait`,
    ),
  );
  assert.deepEqual(
    fs.readdirSync(folder).sort(),
    [...before, 'locked-2'].sort(),
    'the second converter made or removed nothing beside --out',
  );
  assert.equal(await exited, 0, stderr);
  // the first one's dataset alone, and no lock left
  const dataset = readDatasetJson(out);
  assert.deepEqual(Object.keys(dataset.variables), ['t']);
  assert.deepEqual(fs.readdirSync(out).sort(), ['dataset.json', 't', 'values.zarr']);
  assert.equal(fs.existsSync(path.join(folder, '.locked.lock')), false);
});

test('a lock left by a dead converter is taken over, and released at the end', () => {
  const out = path.join(folder, 'stale-lock');
  const lock = path.join(folder, '.stale-lock.lock');
  // a pid that is not running: beyond the kernel's largest
  fs.writeFileSync(lock, JSON.stringify({ pid: 4194305, started: '2020-01-01T00:00:00.000Z' }));
  const { code, stderr } = convert(
    '--out',
    out,
    '--var',
    `t=${writeDumps('stale-lock-run')}/T_*.txt`,
  );
  assert.equal(code, 0, stderr);
  assert.equal(fs.existsSync(lock), false);
  // a run refused once it holds the lock releases it too
  const thesis = path.join(folder, 'lock-thesis');
  fs.mkdirSync(thesis);
  fs.writeFileSync(path.join(thesis, 'thesis.tex'), '');
  const refused = convert('--out', thesis, '--var', `t=${writeDumps('lock-thesis-run')}/T_*.txt`);
  assert.match(refused.stderr, /no Canyon dataset\.json/);
  const held = fs.readdirSync(folder).filter((name) => /\.lock(\.\d+)?$/.test(name));
  assert.deepEqual(held, []);
});

test("a file beside --out with the lock's name that is no lock is left as it is", () => {
  const out = path.join(folder, 'notes-lock');
  const file = path.join(folder, '.notes-lock.lock');
  fs.writeFileSync(file, 'my notes\n');
  const { code, stderr } = convert(
    '--out',
    out,
    '--var',
    `t=${writeDumps('notes-lock-run')}/T_*.txt`,
  );
  assert.equal(code, 1);
  assert.match(
    stderr,
    /^error: --out .*notes-lock: .*\.notes-lock\.lock is there and is not a Canyon lock; move it/m,
  );
  assert.equal(fs.readFileSync(file, 'utf8'), 'my notes\n');
  assert.equal(fs.existsSync(out), false);
});
