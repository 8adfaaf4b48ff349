// npm run bench's command line: --help prints its usage, and an option it does not know is said
// as a user reads it (not a TypeError with a stack).
import test from 'node:test';
import assert from 'node:assert/strict';
import { runTool } from '../helpers/runTool.js';

test('npm run bench -- --help prints the usage; an unknown option says so', () => {
  const help = runTool('tools/bench.js', ['--help']);
  assert.equal(help.code, 0, help.stderr);
  assert.match(help.stdout, /^Usage: npm run bench/);
  assert.match(
    help.stdout,
    /parts: convert, convert-netcdf, buildings, render, streamlines, scale/,
  );
  const unknown = runTool('tools/bench.js', ['--nope']);
  assert.equal(unknown.code, 1);
  assert.match(unknown.stderr, /^error: Unknown option '--nope'\n\nUsage: npm run bench/);
  assert.doesNotMatch(unknown.stderr, /at .*\.js:\d+/, 'no stack');
});
