// Ctrl-C, SIGTERM and SIGHUP at any moment of a conversion, PNG or Zarr: the converter exits with
// the signal's status within 2 s, leaves no partial folder, lock or other sibling of --out, and
// the dataset already in --out is exactly as it was. The moments are read off the partial
// folder: while frames are read, while the PNG frames are encoded, while the store is written.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { once } from 'node:events';
import { spawn } from 'node:child_process';
import { temporaryFolder } from '../../helpers/temporary.js';
import { convertOk } from '../../helpers/runTool.js';
import { REPOSITORY } from '../../helpers/sharedData.js';
import { netcdf3Layout, encodeValues } from '../../helpers/netcdf3Writer.js';
import { writeEulagDump } from '../../../tools/fixtures/eulagWriter.js';

const folder = temporaryFolder();
const EXIT = { SIGINT: 130, SIGTERM: 143, SIGHUP: 129 };

/** A NetCDF-3 file of `frames` frames of nx × ny × nz floats: a few seconds to convert. */
function writeRun(file, [nx, ny, nz], frames) {
  const spec = {
    version: 2,
    record: 'time',
    dimensions: { time: frames, z: nz, y: ny, x: nx },
    variables: [
      { name: 'time', dimensions: ['time'], type: 'double', attributes: { units: 's' } },
      ...['z', 'y', 'x'].map((axis) => ({
        name: axis,
        dimensions: [axis],
        type: 'double',
        attributes: { units: 'm', axis: axis.toUpperCase() },
      })),
      { name: 'theta', dimensions: ['time', 'z', 'y', 'x'], type: 'float', attributes: {} },
    ],
  };
  const layout = netcdf3Layout(spec);
  const at = Object.fromEntries(layout.variables.map((variable) => [variable.name, variable]));
  const fd = fs.openSync(file, 'w');
  const write = (bytes, position) => fs.writeSync(fd, bytes, 0, bytes.length, position);
  write(layout.header, 0);
  for (const [axis, n] of [
    ['z', nz],
    ['y', ny],
    ['x', nx],
  ])
    write(
      encodeValues(
        'double',
        Array.from({ length: n }, (_, i) => 2 * i + 1),
      ),
      at[axis].begin,
    );
  const values = new Float32Array(nx * ny * nz);
  for (let t = 0; t < frames; t++) {
    write(encodeValues('double', [60 * t]), at.time.begin + t * layout.recordSize);
    for (let n = 0; n < values.length; n++)
      values[n] = 290 + 10 * Math.sin(n * 0.001 + t) + (n % 7);
    const bytes = Buffer.from(values.buffer.slice(0));
    write(bytes.swap32(), at.theta.begin + t * layout.recordSize);
  }
  fs.closeSync(fd);
}

const input = path.join(folder, 'run.nc');
writeRun(input, [256, 256, 64], 8);

// a small dataset already in each --out, which must come through untouched
const dumps = path.join(folder, 'dumps');
fs.mkdirSync(dumps);
writeEulagDump(path.join(dumps, 'T_0.txt'), new Float32Array(4 * 3 * 2).fill(300.5), {
  dimensions: [4, 3, 2],
  spacing: [1, 1, 1],
});
const earlier = path.join(folder, 'earlier');
convertOk(earlier, '--var', `temperature=${dumps}/T_*.txt`);
fs.writeFileSync(path.join(earlier, 'NOTES.md'), 'my notes');

/** Every file below a folder with its bytes. */
function snapshot(root) {
  const files = {};
  for (const entry of fs.readdirSync(root, { recursive: true, withFileTypes: true })) {
    if (!entry.isFile()) continue;
    const file = path.join(entry.parentPath ?? entry.path, entry.name);
    files[path.relative(root, file)] = fs.readFileSync(file).toString('base64');
  }
  return files;
}

/** What a moment waits for in the partial folder: a path below it that exists. */
const MOMENTS = {
  // the first frame's float32 spill
  reading: (partial) => fs.existsSync(path.join(partial, '.raw', 'theta.0.f32')),
  // a PNG frame being written (pngStream writes NAME.partial, then renames it)
  encoding: (partial) =>
    fs.existsSync(path.join(partial, 'theta')) &&
    fs.readdirSync(path.join(partial, 'theta')).length > 0,
  // a brick of the store
  pyramid: (partial) => fs.existsSync(path.join(partial, 'store.zarr', '0', 'theta', 'c')),
};

async function until(ready, child, what) {
  for (let n = 0; n < 1200; n++) {
    if (child.exitCode !== null) throw new Error(`the conversion ended before ${what}`);
    if (ready()) return;
    await new Promise((resolve) => setTimeout(resolve, 10));
  }
  throw new Error(`no ${what} within 12 s`);
}

const cases = [
  ['zarr', 'reading', 'SIGINT'],
  ['zarr', 'encoding', 'SIGTERM'],
  ['zarr', 'pyramid', 'SIGHUP'],
  ['zarr', 'pyramid', 'SIGINT'],
  ['zarr', 'pyramid', 'SIGTERM'],
  ['png', 'reading', 'SIGHUP'],
  ['png', 'encoding', 'SIGINT'],
  ['png', 'encoding', 'SIGTERM'],
];

for (const [format, moment, signal] of cases) {
  test(`${signal} while ${moment} (--format ${format}): exit ${EXIT[signal]} within 2 s, nothing left`, async () => {
    const parent = path.join(folder, `${format}-${moment}-${signal}`);
    const out = path.join(parent, 'dataset');
    fs.cpSync(earlier, out, { recursive: true });
    const before = { listing: fs.readdirSync(parent), files: snapshot(out) };
    const child = spawn(
      process.execPath,
      [
        path.join(REPOSITORY, 'tools/convert.js'),
        '--out',
        out,
        '--format',
        format,
        '--var',
        `theta=${input}:theta`,
      ],
      { stdio: ['ignore', 'ignore', 'pipe'] },
    );
    let stderr = '';
    child.stderr.on('data', (chunk) => (stderr += chunk));
    const exited = once(child, 'exit');
    const partial = path.join(parent, `.dataset.partial-${child.pid}`);
    await until(() => MOMENTS[moment](partial), child, moment);
    const signalled = performance.now();
    child.kill(signal);
    const timer = setTimeout(() => child.kill('SIGKILL'), 10000);
    const [code, killedBy] = await exited;
    clearTimeout(timer);
    const seconds = (performance.now() - signalled) / 1000;
    assert.equal(code, EXIT[signal], `exit ${code} (${killedBy}): ${stderr}`);
    assert.ok(seconds < 2, `exited ${seconds.toFixed(2)} s after ${signal}`);
    assert.match(stderr, new RegExp(`interrupted: nothing was written \\(${signal}\\)\\n$`));
    assert.doesNotMatch(stderr, /ENOTEMPTY|at .*\.js:\d+/);
    assert.deepEqual(fs.readdirSync(parent), before.listing);
    assert.deepEqual(snapshot(out), before.files);
  });
}
