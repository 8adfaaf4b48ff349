// The layout's rules of import (README "Layout"): no import runs back up the tree. src/render
// and src/app do not import each other, nothing in src/ imports nodes/ except the entry
// (src/canyon.js), and a store frame is told by its URL in one module (src/frames/storeFrames.js).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { Linter } from 'eslint';
import { REPOSITORY } from './helpers/sharedData.js';

/** Every .js file under `folder` (relative to the repository) with the paths it imports. */
function imports(folder) {
  const found = [];
  const walk = (relative) => {
    for (const entry of fs.readdirSync(path.join(REPOSITORY, relative), { withFileTypes: true })) {
      const child = path.join(relative, entry.name);
      if (entry.isDirectory()) walk(child);
      else if (entry.name.endsWith('.js')) {
        const text = fs.readFileSync(path.join(REPOSITORY, child), 'utf8');
        const targets = [...text.matchAll(/(?:^|\n)\s*(?:import|export)\b[^'"]*?from\s+'([^']+)'/g)]
          .map((match) => match[1])
          .filter((target) => target.startsWith('.'))
          .map((target) => path.normalize(path.join(path.dirname(child), target.split('?')[0])));
        found.push({ file: child, targets, text });
      }
    }
  };
  walk(folder);
  return found;
}

test('no import runs back up the tree', () => {
  const wrong = [];
  for (const { file, targets } of imports('src')) {
    for (const target of targets) {
      if (file.startsWith('src/render/') && target.startsWith('src/app/'))
        wrong.push(`${file} → ${target}`);
      if (file.startsWith('src/app/') && target.startsWith('src/render/'))
        wrong.push(`${file} → ${target}`);
      if (target.startsWith('nodes/') && file !== 'src/canyon.js')
        wrong.push(`${file} → ${target}`);
    }
  }
  assert.deepEqual(wrong, []);
});

test('a store frame is told by its URL in one module', () => {
  const users = imports('src')
    .filter(({ text }) => /\bisZarrFrame\b/.test(text))
    .map(({ file }) => file)
    .sort();
  assert.deepEqual(users, ['src/frames/storeFrames.js', 'src/shared/zarr/zarrFrames.js']);
});

// README "Layout": no production function is over 80 lines (blank lines and comments left out,
// a function's closures counted in it, as ESLint's max-lines-per-function counts)
const LONGEST_FUNCTION = 80;

test(`no production function is over ${LONGEST_FUNCTION} lines`, () => {
  const linter = new Linter();
  const config = {
    languageOptions: { ecmaVersion: 'latest', sourceType: 'module' },
    rules: {
      'max-lines-per-function': [
        'error',
        { max: LONGEST_FUNCTION, skipBlankLines: true, skipComments: true },
      ],
    },
  };
  const long = [];
  for (const folder of ['src', 'nodes', 'tools'])
    for (const { file, text } of imports(folder))
      for (const message of linter.verify(text, config, file))
        if (message.ruleId === 'max-lines-per-function')
          long.push(`${file}:${message.line} ${message.message}`);
  assert.deepEqual(long, []);
});
