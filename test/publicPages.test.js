// The pages Vite copies into dist/ as they are (public/, such as the seed paper's Figure 2) carry
// Canyon's content security policy themselves: no inline or evaluated script from the data they
// show (the pages Vite builds get it from vite.config.js, tested in the browser).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { REPOSITORY } from './helpers/sharedData.js';

function htmlFiles(folder) {
  return fs
    .readdirSync(folder, { withFileTypes: true, recursive: true })
    .filter((entry) => entry.isFile() && entry.name.endsWith('.html'))
    .map((entry) => path.join(entry.parentPath ?? entry.path, entry.name));
}

test("public/'s pages carry the content security policy", () => {
  const pages = htmlFiles(path.join(REPOSITORY, 'public')).filter(
    (file) => !file.includes(`${path.sep}datasets${path.sep}`),
  );
  assert.ok(pages.length > 0);
  for (const file of pages) {
    const html = fs.readFileSync(file, 'utf8');
    const policy = /<meta http-equiv="Content-Security-Policy" content="([^"]*)"/.exec(html)?.[1];
    assert.match(policy ?? '', /script-src 'self';/, file);
    assert.doesNotMatch(policy, /unsafe-eval|script-src[^;]*unsafe-inline/, file);
  }
});
