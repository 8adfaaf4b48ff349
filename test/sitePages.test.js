// The site's own pages are reached by the addresses its links give, under `npm start` (the dev
// server as it runs it, without the test pages) and in `npm run build`'s dist/ (previewed): the
// header's link to the paper's Figure 2 (`./figure2/`) was a 404 under npm start, as Vite serves
// public/'s files by their exact names only.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { build, preview } from 'vite';
import { REPOSITORY } from './helpers/sharedData.js';
import { startVite } from './helpers/viteServer.js';
import { temporaryFolder } from './helpers/temporary.js';
import { makeSample, SAMPLE_DATASET } from '../tools/sample.js';
import { figure2FilesMissing, FIGURE2_FOLDER, writeFigure2Files } from '../tools/sample/figure2.js';
import { buildLibrary } from '../tools/buildLibrary.js';

/** The sample and Figure 2's files, as npm start leaves them. */
async function sampleAsStartMakesIt() {
  process.chdir(REPOSITORY);
  if (!fs.existsSync(path.join(SAMPLE_DATASET, 'dataset.json'))) await makeSample({ quiet: true });
  else if (figure2FilesMissing()) writeFigure2Files(SAMPLE_DATASET, FIGURE2_FOLDER);
}

/** The relative files a page names (src, href, url attributes), outside its inline X3D text. */
function namedFiles(html) {
  return [...html.matchAll(/\b(?:src|href|url)=["']([^"'#:]+)["']/g)].map((match) => match[1]);
}

/** Checks that Figure 2 and everything it names is served from `origin`. */
async function assertFigure2Served(origin) {
  const folder = await fetch(`${origin}/figure2/`);
  assert.equal(folder.status, 200, '/figure2/');
  assert.match(folder.headers.get('content-type'), /text\/html/);
  const html = await folder.text();
  assert.match(html, /the seed paper's Figure 2/);
  const bare = await fetch(`${origin}/figure2`, { redirect: 'manual' });
  assert.equal(bare.status, 301, '/figure2 is sent to the folder its page is relative to');
  assert.equal(bare.headers.get('location'), '/figure2/');
  const files = namedFiles(html);
  assert.ok(files.includes('../canyon.js') && files.includes('aqm/aqm_frame0.png'), files);
  for (const file of files) {
    const response = await fetch(new URL(file, `${origin}/figure2/`));
    assert.equal(response.status, 200, `${file}, named by /figure2/`);
  }
  const index = await (await fetch(`${origin}/`)).text();
  assert.match(index, /href="\.\/figure2\/"/, "the header's link");
  const missing = await fetch(`${origin}/no-such-folder/`);
  assert.equal(missing.status, 404, 'a missing folder stays a 404');
}

test("the header's link to Figure 2 opens it under npm start", { timeout: 600000 }, async () => {
  await sampleAsStartMakesIt();
  const vite = await startVite({ testPages: false });
  try {
    await assertFigure2Served(vite.origin);
  } finally {
    await vite.close();
  }
});

test('and in the built site (dist/)', { timeout: 600000 }, async () => {
  await sampleAsStartMakesIt();
  const outDir = path.join(temporaryFolder(), 'dist');
  await build({ root: REPOSITORY, logLevel: 'silent', build: { outDir, emptyOutDir: true } });
  await buildLibrary(outDir);
  const server = await preview({
    root: REPOSITORY,
    logLevel: 'silent',
    build: { outDir },
    preview: { port: 0, host: '127.0.0.1' },
  });
  try {
    await assertFigure2Served(server.resolvedUrls.local[0].replace(/\/$/, ''));
  } finally {
    await new Promise((resolve) => server.httpServer.close(resolve));
  }
});
