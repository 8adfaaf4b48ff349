// Render benchmark: milliseconds per frame of Canyon's hybrid ray caster in headless Chromium on
// SwiftShader, with the standard bench view and transfer function of ../shared/bench/peers, and
// the vtk.js peer on the same dataset in the same run (when ../shared/bench/peers is there) so the
// two can be compared as a ratio: the two are measured in turn over several rounds (--rounds,
// 5 by default), as the load of a shared machine drifts. Screenshots of both go to .bench/render/.
// --style shaded|mip|iso|opacity|all draws the volume in those view styles instead (all: the four
// in turn), on the Madrid slices unless --dataset says otherwise, vtk.js with its equivalents
// (vtkStyle.js); --iso is the isosurface's value in codes (170 on Madrid, else the window's
// middle).
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { startVite } from '../support/viteServer.js';
import { launchBrowser, serve, trustDatasetOrigins } from '../support/chromium.js';
import { madridDataset } from '../fixtures/madridDataset.js';
import { SAMPLE_DATASET } from '../sample.js';
import { measureVtkStyle } from './vtkStyle.js';
import { renderOptions } from './renderOptions.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const peers = path.resolve(root, '../shared/bench/peers');
const STYLES = ['opacity', 'shaded', 'mip', 'iso'];

/** One Canyon measurement: { msPerFrame: { median, p95, n }, … }. */
export async function measureCanyon(options) {
  const { dataset, size, sd, window, opacity, buildings, frames, style, iso, screenshot } =
    renderOptions(options);
  const [width, height] = size.split('x').map(Number);
  const vite = await startVite();
  const data = await serve({ '/': path.resolve(dataset) });
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage();
    // what the page said, to name why it never got ready (an edit that broke a module, say)
    const said = [];
    page.on('pageerror', (error) => said.push(error.message));
    page.on('console', (message) => message.type() === 'error' && said.push(message.text()));
    await page.setViewport({ width, height });
    const query = new URLSearchParams({
      dataset: `${data.origin}/`,
      w: width,
      h: height,
      sd,
      window,
      opacity,
      buildings,
      style,
      ...(iso === undefined ? {} : { iso }),
    });
    await trustDatasetOrigins(page, [data.origin]);
    await page.goto(`http://127.0.0.1:${vite.port}/tools/bench/render.html?${query}`);
    await page.waitForFunction('window.ready === true', { timeout: 180000 }).catch(() => {
      throw new Error(
        `the Canyon bench page drew nothing in 180 s (${style}, ${dataset}); it said: ${said.join('; ') || 'nothing'}`,
      );
    });
    const result = await page.evaluate((n) => window.runBench(n), Number(frames));
    if (screenshot) await page.screenshot({ path: screenshot });
    return {
      renderer: 'canyon',
      dataset: path.basename(path.resolve(dataset)),
      size,
      sampleDistanceVoxels: Number(sd),
      buildings: buildings === '1',
      window,
      opacity: Number(opacity),
      style,
      ...(style === 'iso' ? { isoCode: Number(iso) } : {}),
      msPerFrame: result,
    };
  } finally {
    await browser.close();
    await data.close();
    await vite.close();
  }
}

/** A writable copy of ../shared/bench/peers in `work`, npm-installed once; null without it. */
function peersInstall(work) {
  if (!fs.existsSync(path.join(peers, 'run.mjs'))) return null;
  const copy = path.join(work, 'peers');
  if (!fs.existsSync(path.join(copy, 'node_modules'))) {
    fs.cpSync(peers, copy, { recursive: true });
    execFileSync('npm', ['install', '--no-audit', '--no-fund', '--silent'], {
      cwd: copy,
      stdio: 'ignore',
    });
  }
  return copy;
}

/** The vtk.js peer on the same dataset: its own run.mjs, or in a view style vtkStyle.js. */
export async function measurePeer(work, options) {
  const copy = peersInstall(work);
  if (!copy) return null;
  const chosen = renderOptions(options);
  if (chosen.style !== 'opacity') return measureVtkStyle(copy, chosen);
  const args = ['run.mjs', path.resolve(chosen.dataset)];
  for (const name of ['size', 'sd', 'frames', 'buildings', 'window', 'opacity'])
    args.push(`--${name}`, chosen[name]);
  if (chosen.screenshot) args.push('--screenshot', chosen.screenshot);
  const output = execFileSync(process.execPath, args, { cwd: copy, encoding: 'utf8' });
  return JSON.parse(output.trim().split('\n').at(-1));
}

/** The median of a list of numbers. */
const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
};

/**
 * Canyon and the peer measured in turn, `rounds` times, so that both see the same load on a
 * shared machine: per renderer the median over rounds of each round's median and p95, and the
 * ratio of the medians with each round's own ratio.
 */
async function alternate(options, rounds, screenshots) {
  const canyonRounds = [];
  const peerRounds = [];
  let canyon = null;
  for (let round = 0; round < rounds; round++) {
    const first = round === 0;
    canyon = await measureCanyon({ ...options, screenshot: first ? screenshots.canyon : null });
    canyonRounds.push(canyon.msPerFrame);
    const peer =
      options.peer === false
        ? null
        : await measurePeer(screenshots.folder, {
            ...options,
            screenshot: first ? screenshots.peer : null,
          });
    if (peer) peerRounds.push({ ...peer.msPerFrame, renderer: peer.peer });
  }
  const summary = (list) => ({
    median: +median(list.map((entry) => entry.median)).toFixed(1),
    p95: +median(list.map((entry) => entry.p95)).toFixed(1),
    n: list.reduce((sum, entry) => sum + entry.n, 0),
    rounds: list.map((entry) => +entry.median.toFixed(1)),
  });
  const result = { ...canyon, msPerFrame: summary(canyonRounds) };
  if (peerRounds.length > 0) {
    result.peer = { renderer: peerRounds[0].renderer, msPerFrame: summary(peerRounds) };
    result.ratioToPeer = +(result.msPerFrame.median / result.peer.msPerFrame.median).toFixed(3);
    result.ratioPerRound = canyonRounds.map(
      (entry, n) => +(entry.median / peerRounds[n].median).toFixed(3),
    );
  }
  return result;
}

/** A measurement's row in the summary: the medians and p95s, and the ratio to vtk.js. */
function summaryEntry(measured) {
  const entry = {
    canyonMedianMs: measured.msPerFrame.median,
    canyonP95Ms: measured.msPerFrame.p95,
  };
  if (measured.peer)
    Object.assign(entry, {
      vtkMedianMs: measured.peer.msPerFrame.median,
      vtkP95Ms: measured.peer.msPerFrame.p95,
      ratio: measured.ratioToPeer,
      ratioPerRound: measured.ratioPerRound.join(' '),
    });
  return entry;
}

/** The view styles `--style` names, its --iso checked: one of STYLES, or all of them. */
function chosenStyles(style, iso) {
  const styles = style === 'all' ? STYLES : [style];
  if (!STYLES.includes(styles[0]))
    throw new Error(`--style ${style}: expected one of ${[...STYLES, 'all'].join(', ')}`);
  if (iso !== undefined && !(Number(iso) > 0 && Number(iso) <= 255))
    throw new Error(`--iso ${iso}: expected the isosurface's value as a code, above 0 up to 255`);
  return styles;
}

/**
 * --style: each chosen view style in turn on the Madrid slices or --dataset, Canyon and vtk.js
 * alternating as everywhere else. Madrid's defaults: the window 150:180 and the isosurface at
 * code 170, around the warm air near the ground (above the fourth level the air is 164–167
 * everywhere, so the window's middle, 165, would be a surface of noise filling the upper half);
 * elsewhere the window 1:255 and the isosurface at its middle.
 */
async function styleBench({ style, iso, dataset, window, ...options }, rounds, folder) {
  const styles = chosenStyles(style, iso);
  let chosen = dataset;
  let codes = window;
  let isoCode = iso;
  if (!chosen) {
    chosen = await madridDataset(path.join(folder, 'madrid'));
    if (!chosen)
      throw new Error(
        '--style draws the Madrid slices, but ../shared/data/madrid-aqm/greyscale is not there: pass --dataset DIR',
      );
    codes ??= '150:180';
    isoCode ??= '170';
  }
  codes ??= '1:255';
  const [low, high] = codes.split(':').map(Number);
  isoCode ??= String((low + high) / 2);
  const name = path.basename(path.resolve(chosen));
  const result = { dataset: name, window: codes, buildings: options.buildings ?? '1', rounds };
  for (const drawn of styles) {
    const label = `${name}-${drawn}`;
    const measured = await alternate(
      { ...options, dataset: chosen, window: codes, style: drawn, iso: isoCode },
      rounds,
      {
        folder,
        canyon: path.join(folder, `${label}-canyon.png`),
        peer: path.resolve(folder, `${label}-vtk.png`),
      },
    );
    result[drawn] = {
      ...(drawn === 'iso' ? { isoCode: Number(isoCode) } : {}),
      ...summaryEntry(measured),
    };
  }
  return result;
}

export async function renderBench({ work = '.bench', rounds = 5, ...options } = {}) {
  const folder = path.join(work, 'render');
  fs.mkdirSync(folder, { recursive: true });
  const count = Math.max(1, Number(rounds));
  if (options.style) return { part: 'render', ...(await styleBench(options, count, folder)) };
  if (options.dataset) {
    const measured = await alternate(options, count, {
      folder,
      canyon: path.join(folder, 'canyon.png'),
      peer: path.resolve(folder, 'vtk.png'),
    });
    return { part: 'render', ...measured };
  }
  const result = { part: 'render', rounds: count };
  const cases = [['sample', SAMPLE_DATASET, '1:255']];
  const madrid = await madridDataset(path.join(folder, 'madrid'));
  if (madrid) cases.push(['madrid', madrid, '150:180']);
  for (const [name, dataset, window] of cases) {
    for (const buildings of ['1', '0']) {
      const label = `${name}${buildings === '1' ? 'WithBuildings' : 'VolumeOnly'}`;
      const measured = await alternate({ dataset, window, buildings }, count, {
        folder,
        canyon: path.join(folder, `${label}-canyon.png`),
        peer: path.resolve(folder, `${label}-vtk.png`),
      });
      result[label] = summaryEntry(measured);
    }
  }
  return result;
}
