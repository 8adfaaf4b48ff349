// The Python the Zarr tests run: python/.venv's (made by .ci/run from python/requirements.txt),
// else python3 on the PATH; and why a test skips when it has no zarr-python.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { REPOSITORY } from '../../helpers/sharedData.js';

const VENV = path.join(REPOSITORY, 'python', '.venv', 'bin', 'python');

export const PYTHON = fs.existsSync(VENV) ? VENV : 'python3';

/** Runs the Python with `args`, in the repository, within `timeout` ms. */
export function runPython(args, timeout = 120000) {
  return spawnSync(PYTHON, args, { cwd: REPOSITORY, encoding: 'utf8', timeout });
}

/** Why the tests that need `modules` cannot run (a message for `skip`), or false. */
export function missingPython(modules) {
  const probe = runPython(['-c', `import ${modules.join(', ')}`], 60000);
  if (probe.error?.code === 'ENOENT')
    return `no ${PYTHON}: install Python 3 and pip install -r python/requirements.txt (or run .ci/run)`;
  if (probe.status !== 0)
    return `${PYTHON} cannot import ${modules.join(', ')}: pip install -r python/requirements.txt (or run .ci/run)`;
  return false;
}
