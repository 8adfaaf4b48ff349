// Names a user chose (files, folders, variables) come back in the converter's messages escaped:
// a newline or a control byte as \xNN and a double quote as \", so that a message stays one line
// and no name can end a quoted text early.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { temporaryFolder } from '../../helpers/temporary.js';
import { runTool } from '../../helpers/runTool.js';
import { printable, printablePath } from '../../../tools/io/printable.js';

const folder = temporaryFolder();
const convert = (...args) => runTool('tools/convert.js', ['--quiet', ...args], { timeout: 30000 });
const odd = 'run "one"\nline two\x1b[31m';
const shown = 'run \\"one\\"\\x0aline two\\x1b[31m';

test('printablePath escapes control characters and double quotes, and keeps the whole name', () => {
  assert.equal(printablePath(odd), shown);
  assert.equal(printablePath('a'.repeat(300)), 'a'.repeat(300));
  assert.equal(printablePath('/data/run 1/T.nc'), '/data/run 1/T.nc');
  // printable, for text from files, keeps its quotes and its cut
  assert.equal(printable('say "hi"\n'), 'say "hi"\\x0a');
});

/** The one line of an error, with its name shown escaped. */
function assertOneLine(stderr, pattern) {
  assert.equal(stderr.split('\n').length, 2, `one line: ${JSON.stringify(stderr)}`);
  assert.match(stderr, pattern);
}

test('a damaged NetCDF file with a newline and a quote in its name: one line, the name escaped', () => {
  const file = path.join(folder, `${odd}.nc`);
  fs.writeFileSync(file, Buffer.concat([Buffer.from('CDF\x01'), Buffer.alloc(20, 0xff)]));
  const { code, stderr } = convert('--out', path.join(folder, 'out'), '--var', `t=${file}:t`);
  assert.equal(code, 1);
  assertOneLine(
    stderr,
    /^error: .*\/run \\"one\\"\\x0aline two\\x1b\[31m\.nc: not a valid NetCDF-3 file/,
  );
});

test('an --out with a newline and a quote in its name, refused: one line, the name escaped', () => {
  const out = path.join(folder, odd);
  fs.mkdirSync(out);
  fs.writeFileSync(path.join(out, 'notes "draft"\n.txt'), 'mine');
  const { code, stderr } = convert('--out', out, '--var', 't=none.txt');
  assert.equal(code, 1);
  assertOneLine(
    stderr,
    /^error: --out .*\/run \\"one\\"\\x0aline two\\x1b\[31m: holds notes \\"draft\\"\\x0a\.txt and no Canyon dataset\.json/,
  );
});

test('a glob with a newline that matches nothing: still one line', () => {
  const { code, stderr } = convert(
    '--out',
    path.join(folder, 'out'),
    '--var',
    `t=${folder}/x\ny*.txt`,
  );
  assert.equal(code, 1);
  assertOneLine(stderr, /x\\x0ay\*\.txt: no file matches/);
});
