// Non-finite values in a converter input (a text "1E+999", a double beyond float32's range) are
// missing, counted in a warning that names the variable, and never make the range Infinity/null.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { runTool } from '../../helpers/runTool.js';
import { temporaryFolder } from '../../helpers/temporary.js';

const folder = temporaryFolder();

/** A 3×2×2 dump of cell centres with the given value text at the first and last points. */
function dumpWith(name, first, last) {
  const lines = [];
  let n = 0;
  for (let k = 0; k < 2; k++)
    for (let j = 0; j < 2; j++)
      for (let i = 0; i < 3; i++) {
        const value = n === 0 ? first : n === 11 ? last : String(300 + n);
        lines.push(`${i + 0.5} ${j + 0.5} ${k + 0.5} ${value}`);
        n++;
      }
  const file = path.join(folder, name);
  fs.writeFileSync(file, `${lines.join('\n')}\n`);
  return file;
}

for (const [label, first, last] of [
  ['Inf and +Infinity', 'Inf', '+Infinity'],
  ['1E+999 and 1D+999', '1E+999', '1D+999'],
  ['beyond float32 (3.5e38, 1e39)', '3.5e38', '1e39'],
]) {
  test(`values ${label} are missing, counted and reported; the range stays finite`, () => {
    const safe = label.replace(/\W+/g, '-');
    const file = dumpWith(`${safe}.txt`, first, last);
    const out = path.join(folder, `out-${safe}`);
    const result = runTool('tools/convert.js', ['--out', out, '--var', `temperature=${file}`]);
    assert.equal(result.code, 0, result.stderr);
    assert.match(result.stderr, /warning: temperature: .*: 2 value\(s\) not finite/);
    const dataset = JSON.parse(fs.readFileSync(path.join(out, 'dataset.json'), 'utf8'));
    assert.deepEqual(dataset.variables.temperature.range, [301, 310]);
  });
}

test('a file of only non-finite values says every value is missing', () => {
  const lines = [];
  for (let i = 0; i < 2; i++) lines.push(`${i} 0 0 1e999`);
  const file = path.join(folder, 'all-inf.txt');
  fs.writeFileSync(file, `${lines.join('\n')}\n`);
  const result = runTool('tools/convert.js', [
    '--out',
    path.join(folder, 'out-all'),
    '--var',
    `temperature=${file}`,
  ]);
  assert.equal(result.code, 1);
  assert.match(result.stderr, /error: --var temperature: every value is missing/);
  assert.doesNotMatch(result.stderr, /\n\s+at /);
});
