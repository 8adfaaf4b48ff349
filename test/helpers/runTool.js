// Runs one of the project's command-line tools as a user would, capturing its output.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { REPOSITORY } from './sharedData.js';
import { readDatasetJson } from '../../tools/io/datasetReader.js';

export function runTool(script, args, options = {}) {
  const result = spawnSync(process.execPath, [path.join(REPOSITORY, script), ...args], {
    cwd: options.cwd ?? REPOSITORY,
    encoding: 'utf8',
    env: { ...process.env, ...options.env },
    timeout: options.timeout ?? 300000,
  });
  return {
    code: result.status,
    stdout: result.stdout,
    stderr: result.stderr,
    signal: result.signal,
  };
}

/**
 * Runs `npm run convert -- --quiet --out OUT …args` as a user would, fails the test with its
 * stderr unless it succeeds, and returns the dataset written.
 */
export function convertOk(out, ...args) {
  const result = runTool('tools/convert.js', ['--quiet', '--out', out, ...args]);
  assert.equal(result.code, 0, result.stderr);
  return readDatasetJson(out);
}
