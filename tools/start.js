#!/usr/bin/env node
// npm start: builds the sample dataset when it is missing or outdated, then serves the viewer
// (Vite).
// npm run build: the same, then writes the static site to dist/.
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { makeSample, sampleNeedsMaking, SAMPLE_DATASET } from './sample.js';
import { figure2FilesMissing, FIGURE2_FOLDER, writeFigure2Files } from './sample/figure2.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const { values } = parseArgs({
  options: { build: { type: 'boolean' }, port: { type: 'string' }, host: { type: 'string' } },
});

process.chdir(root);
// missing, or made by an older Canyon without a variable the viewer now offers (wind_speed)
const why = sampleNeedsMaking();
if (why) {
  process.stdout.write(`${why}: making it (once; about a minute).\n`);
  await makeSample();
} else if (figure2FilesMissing()) {
  // the Figure 2 page's files come from the sample: a sample made elsewhere (npm run sample
  // --out, the tests) leaves them out
  writeFigure2Files(SAMPLE_DATASET, FIGURE2_FOLDER);
}
const vite = await import('vite');
if (values.build) {
  await vite.build({ root, logLevel: 'info' });
  const { buildLibrary } = await import('./buildLibrary.js');
  await buildLibrary();
  process.stdout.write(
    'dist/ is a static site: serve it with any HTTP server; dist/canyon.js (+ canyon.css) embeds Canyon in any page.\n',
  );
} else {
  const server = await vite.createServer({
    root,
    server: { port: values.port ? Number(values.port) : 5173, host: values.host ?? 'localhost' },
  });
  await server.listen();
  server.printUrls();
}
