// Runs one of the project's command-line tools as a user would, capturing its output.
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { REPOSITORY } from './sharedData.js';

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
