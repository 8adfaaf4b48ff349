// The vtk.js peer in a view style (shaded, mip, iso) for the render benchmark. The peer's run.mjs
// takes no style, so this does its part for the styled runs: it copies vtkStylePage.js beside
// the peer's vtk-page.js in the writable peers install (where @kitware/vtk.js and esbuild are),
// bundles it with that esbuild, and times the page in the same headless Chromium as Canyon's
// bench, printing nothing: the result has run.mjs's shape ({ peer, msPerFrame, … }).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchBrowser, serve } from '../support/chromium.js';
import { renderOptions } from './renderOptions.js';

const here = path.dirname(fileURLToPath(import.meta.url));

/** Bundles the styled page inside the peers install `copy`; returns the folder to serve. */
async function buildPage(copy) {
  const entry = path.join(copy, 'canyon-style-page.js');
  fs.copyFileSync(path.join(here, 'vtkStylePage.js'), entry);
  const out = path.join(copy, '.build-style');
  fs.mkdirSync(out, { recursive: true });
  const esbuild = path.join(copy, 'node_modules/esbuild/lib/main.js');
  if (!fs.existsSync(esbuild))
    throw new Error(
      `no esbuild in the peers install ${copy}: delete it so the bench installs it again`,
    );
  const { build } = await import(pathToFileURL(esbuild).href);
  await build({
    entryPoints: [entry],
    bundle: true,
    format: 'esm',
    outfile: path.join(out, 'page.js'),
    logLevel: 'warning',
  });
  fs.writeFileSync(
    path.join(out, 'index.html'),
    '<!doctype html><html><body><script type="module" src="page.js"></script></body></html>',
  );
  return out;
}

/** The peer's version, as run.mjs names it. */
function peerName(copy) {
  const pkg = JSON.parse(fs.readFileSync(path.join(copy, 'package.json'), 'utf8'));
  return `vtk.js ${pkg.dependencies['@kitware/vtk.js']}`;
}

/** A styled vtk.js measurement (renderOptions: dataset, style, …) in the peers install `copy`. */
export async function measureVtkStyle(copy, options) {
  const chosen = renderOptions(options);
  const [width, height] = chosen.size.split('x').map(Number);
  const page = await buildPage(copy);
  const server = await serve({ '/data/': path.resolve(chosen.dataset), '/': page });
  const browser = await launchBrowser();
  try {
    const tab = await browser.newPage();
    await tab.setViewport({ width, height, deviceScaleFactor: 1 });
    const query = new URLSearchParams({ dataset: `${server.origin}/data`, w: width, h: height });
    for (const name of ['sd', 'buildings', 'window', 'opacity', 'style', 'iso'])
      if (chosen[name] !== undefined) query.set(name, chosen[name]);
    await tab.goto(`${server.origin}/index.html?${query}`);
    await tab.waitForFunction('window.styled === true || window.failed', { timeout: 180000 });
    const failed = await tab.evaluate('window.failed');
    if (failed) throw new Error(`the vtk.js page (style ${chosen.style}) failed: ${failed}`);
    const result = await tab.evaluate(`window.runBench(${Number(chosen.frames)})`);
    if (chosen.screenshot) await tab.screenshot({ path: chosen.screenshot });
    return { peer: peerName(copy), style: chosen.style, msPerFrame: result };
  } finally {
    await browser.close();
    await server.close();
  }
}
