// npm run goldens: renders the golden-image scenes again and keeps the renders as the new goldens
// (test/golden/*.png). Look at them (and at git diff) before committing.
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const result = spawnSync(
  process.execPath,
  [
    '--test',
    '--test-reporter=spec',
    // one browser at a time: the renders are compared pixel by pixel
    '--test-concurrency=1',
    'test/browser/pages.test.js',
    'test/browser/sections.test.js',
    'test/browser/viewStyles.test.js',
    'test/browser/scaleGoldens.test.js',
  ],
  { cwd: root, stdio: 'inherit', env: { ...process.env, CANYON_UPDATE_GOLDENS: '1' } },
);
process.exit(result.status ?? 1);
