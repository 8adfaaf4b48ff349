// A temporary folder per test file, removed when the process exits.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export function temporaryFolder(prefix = 'canyon-test-') {
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), prefix));
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  return folder;
}
