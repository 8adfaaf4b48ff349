// A footprint of 10⁶ vertices converts in seconds, and SIGTERM while a large footprint is being
// triangulated ends the converter at once, leaving no partial folder.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { once } from 'node:events';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';
import { REPOSITORY } from '../../helpers/sharedData.js';
import { writePolygonShapefile } from '../../../tools/fixtures/shapefileWriter.js';

const folder = temporaryFolder();
const FIELDS = [
  { name: 'id', type: 'N', length: 8 },
  { name: 'height', type: 'N', length: 5 },
];

/** One footprint of n vertices around (500, 500): radius(k) in metres. */
function footprint(name, n, radius) {
  const ring = [];
  for (let k = 0; k < n; k++) {
    const angle = (2 * Math.PI * k) / n;
    ring.push([500 + radius(k) * Math.cos(angle), 500 + radius(k) * Math.sin(angle)]);
  }
  const base = path.join(folder, name);
  writePolygonShapefile(base, [{ rings: [ring], properties: { id: 1, height: 10 } }], FIELDS);
  return `${base}.shp`;
}

const partials = (out) =>
  fs.readdirSync(path.dirname(out)).filter((name) => name.startsWith(`.${path.basename(out)}.`));

// (before: more than 12 minutes in earcut, then a stack overflow)
test('a footprint of 10⁶ vertices converts in seconds', { timeout: 60000 }, () => {
  const file = footprint('circle', 1e6, () => 100);
  const out = path.join(folder, 'circle-out');
  const result = runTool('tools/convert.js', ['--out', out, '--buildings', file]);
  assert.equal(result.code, 0, result.stderr);
  const x3d = fs.readFileSync(path.join(out, 'buildings.x3d'), 'utf8');
  // every mesh within 16-bit indices
  for (const [, index] of x3d.matchAll(/index='([^']*)'/g))
    assert.ok(Math.max(...index.split(' ').map(Number)) < 65536);
});

test('SIGTERM while a large footprint is triangulated exits within 2 s, leaving nothing', async () => {
  // a zigzag of 5 m at 2 mm steps: ear clipping spends minutes on it
  const file = footprint('zigzag', 300000, (k) => 100 + (k % 2) * 5);
  const out = path.join(folder, 'zigzag-out');
  const child = spawn(process.execPath, [
    path.join(REPOSITORY, 'tools/convert.js'),
    '--out',
    out,
    '--buildings',
    file,
  ]);
  let stdout = '';
  let stderr = '';
  child.stderr.on('data', (chunk) => (stderr += chunk));
  const exited = once(child, 'exit');
  // the converter names its source just before it reads and triangulates the buildings
  await new Promise((resolve) => {
    child.stdout.on('data', (chunk) => {
      stdout += chunk;
      if (/buildings: zigzag\.shp/.test(stdout)) resolve();
    });
  });
  await new Promise((resolve) => setTimeout(resolve, 1500));
  assert.equal(child.exitCode, null, 'still converting when the signal comes');
  // (beside its lock, .NAME.lock)
  assert.equal(
    partials(out).filter((name) => name.includes('.partial-')).length,
    1,
    'a partial folder exists while it works',
  );
  const signalled = performance.now();
  child.kill('SIGTERM');
  const timer = setTimeout(() => child.kill('SIGKILL'), 10000);
  const [code, signal] = await exited;
  clearTimeout(timer);
  const seconds = (performance.now() - signalled) / 1000;
  assert.ok(seconds < 2, `exited ${seconds.toFixed(2)} s after SIGTERM (${code}, ${signal})`);
  assert.notEqual(signal, 'SIGKILL');
  assert.match(stderr, /interrupted: nothing was written/);
  assert.deepEqual(partials(out), []);
  assert.equal(fs.existsSync(out), false);
});
