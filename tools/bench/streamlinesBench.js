// Streamline benchmark on the sample district's wind: streamlines per second of the integrator
// (Node, the same module the page's worker runs, on each of the 12 frames), and in headless
// Chromium the time from a frame change in the viewer to its new lines being drawn: playing on
// (the next frame, prefetched while the last one showed) and jumping (integrated on demand).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startVite } from '../support/viteServer.js';
import { launchBrowser } from '../support/chromium.js';
import { readPng } from '../io/pngFile.js';
import { makeSample, SAMPLE_DATASET } from '../sample.js';
import { vectorFieldFromAtlas } from '../../src/shared/flow/vectorField.js';
import { computeStreamlines } from '../../src/shared/flow/streamlines.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

const median = (values) => [...values].sort((a, b) => a - b)[values.length >> 1];

export async function streamlinesBench() {
  const folder = path.join(root, SAMPLE_DATASET);
  if (!fs.existsSync(path.join(folder, 'dataset.json'))) await makeSample({ quiet: true });
  const dataset = JSON.parse(fs.readFileSync(path.join(folder, 'dataset.json'), 'utf8'));
  const wind = dataset.variables.wind;
  // the page's defaults (StreamLineFlowStyle): 150 lines, 8 voxels apart, seeded at 2 m
  const options = { count: 150, maxLines: 150, separation: 8, maxLength: 300 };
  const perSecond = [];
  const points = [];
  for (const frame of wind.frames) {
    const image = readPng(path.join(folder, frame));
    const field = vectorFieldFromAtlas(image.rgba, dataset.atlas, wind.range, dataset.grid.spacing);
    const result = computeStreamlines(field, options, frame);
    perSecond.push(result.lines.length / result.seconds);
    points.push(result.lines.reduce((sum, line) => sum + line.points.length, 0) / result.seconds);
  }
  const page = await frameChangeTimes();
  return {
    part: 'streamlines',
    integrator: {
      streamlinesPerSecond: Number(median(perSecond).toFixed(1)),
      pointsPerSecond: Math.round(median(points)),
      frames: wind.frames.length,
    },
    viewer: page,
  };
}

/** Seconds from setFrame on the viewer's wind to its new lines drawn. */
async function frameChangeTimes() {
  const vite = await startVite();
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1200, height: 800 });
    await page.goto(`http://127.0.0.1:${vite.port}/`);
    const ready = () =>
      page.waitForFunction(
        () => {
          const node = globalThis.document.getElementById('wind')?._x3domNode;
          return node?.streamlines && node.streamlines.url === node.describeVolume().url;
        },
        { timeout: 120000 },
      );
    await ready();
    // playing on: each next frame after 3 s on the one before (time to prefetch it), then a
    // jump to a frame not seen (integrated when asked for)
    const change = async (index) => {
      const started = Date.now();
      await page.evaluate(
        (frame) => globalThis.document.getElementById('wind')._x3domNode.setFrame(frame, 0),
        index,
      );
      await ready();
      return (Date.now() - started) / 1000;
    };
    const next = [];
    for (let frame = 1; frame <= 4; frame++) {
      await new Promise((resolve) => setTimeout(resolve, 3000));
      next.push(await change(frame));
    }
    const jump = await change(9);
    return {
      nextFrameToLinesMedianSeconds: median(next),
      nextFrameToLinesMaxSeconds: Math.max(...next),
      jumpToLinesSeconds: jump,
    };
  } finally {
    await browser.close();
    await vite.close();
  }
}
