// The 3D probe on a dataset built here: looking straight down at a known column with an opaque
// transfer function, a click gives the top voxel's value (within half a code) at its true
// position and time; over a building it gives the building's id and height.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { runTool } from '../helpers/runTool.js';
import { writeEulagDump } from '../../tools/lib/eulagWriter.js';
import { readDatasetJson } from '../../tools/lib/datasetReader.js';
import { geographicToWorld } from '../../src/shared/viewpoint.js';
import { quantisationError } from '../../src/shared/valueEncoding.js';

const folder = path.join(REPOSITORY, `public/datasets/.probe-${process.pid}`);
const grid = { dimensions: [10, 8, 5], spacing: [4, 4, 4] };
const [nx, ny, nz] = grid.dimensions;
const building = (i, j, k) => i >= 6 && i < 8 && j >= 1 && j < 3 && k < 3;
const value = (i, j, k) => 300 + 0.5 * k + 0.1 * i + 0.03 * j;

function writeDataset() {
  fs.mkdirSync(folder, { recursive: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  const values = new Float32Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++)
        values[i + nx * (j + ny * k)] = building(i, j, k) ? NaN : value(i, j, k);
  writeEulagDump(path.join(folder, 'T_0.txt'), values, grid);
  const out = path.join(folder, 'dataset');
  const { code, stderr } = runTool('tools/convert.js', [
    '--quiet',
    '--out',
    out,
    '--var',
    `temperature=${folder}/T_*.txt`,
    '--units',
    'temperature=K',
    '--buildings',
    'mask',
  ]);
  assert.equal(code, 0, stderr);
  return readDatasetJson(out);
}

/** The viewer's address looking straight down at a grid point, the volume opaque or not. */
function straightDown(origin, [x, y], alpha = 'ff') {
  const eye = geographicToWorld([x, y, 200]);
  const target = geographicToWorld([x, y, 0]);
  const query = new URLSearchParams({
    dataset: `datasets/${path.basename(folder)}/dataset/`,
    camera: [...eye, ...target, 0, 0, -1].join(','),
    tf: `ffffff${alpha}`.repeat(18),
    opacity: '1',
  });
  return `${origin}/?${query}`;
}

test(
  'the 3D probe gives the value under the pointer, or the building',
  { skip: browserSkip, timeout: 180000 },
  async (t) => {
    const dataset = writeDataset();
    const vite = await startVite();
    const browser = await launchBrowser();
    const open = async (point, alpha) => {
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      await page.setViewport({ width: 1200, height: 800 });
      await page.goto(straightDown(vite.origin, point, alpha));
      await page.waitForFunction(() => (window.canyonViewer?.volume?._canyonDrawn ?? 0) > 1, {
        timeout: 90000,
      });
      // the canvas centre is the camera's target
      const centre = await page.evaluate(() => {
        const canvas = document.querySelector('#scene canvas');
        const box = canvas.getBoundingClientRect();
        return [box.left + box.width / 2, box.top + box.height / 2];
      });
      return { page, errors, centre };
    };
    try {
      await t.test('a click over a column gives its top voxel', async () => {
        // the centre of cell (2, 3)
        const { page, errors, centre } = await open([2.5 * 4, 3.5 * 4]);
        await page.mouse.click(...centre);
        await page.waitForFunction(() => window.canyonViewer.probe.last !== null, {
          timeout: 30000,
        });
        const result = await page.evaluate(() => window.canyonViewer.probe.last);
        assert.equal(result.kind, 'volume');
        assert.deepEqual(result.voxel, [2, 3, nz - 1]);
        const { range } = dataset.variables.temperature;
        assert.ok(
          Math.abs(result.value - value(2, 3, nz - 1)) <= quantisationError(range) + 1e-9,
          `${result.value}`,
        );
        assert.ok(
          Math.abs(result.position[0] - 10) < 0.5 && Math.abs(result.position[1] - 14) < 0.5,
          `${result.position}`,
        );
        assert.ok(result.position[2] > 16 && result.position[2] <= 20, `${result.position}`);
        const text = await page.evaluate(() => document.getElementById('probe-result').textContent);
        assert.match(text, /temperature = 30\d\.\d+ K/);
        assert.match(text, /voxel 2, 3, 4/);
        assert.match(text, /m above the ground/);
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test('over a building it names the building and its height', async () => {
        // the building's roof: cells 6..7 × 1..2, 12 m high
        // a clear volume: the ray goes on to the roof
        const { page, errors, centre } = await open([7 * 4, 2 * 4], '00');
        const result = await page.evaluate(([x, y]) => {
          const canvas = document.querySelector('#scene canvas');
          const box = canvas.getBoundingClientRect();
          const scale = canvas.width / box.width;
          return window.canyonViewer.probe.probeAt((x - box.left) * scale, (y - box.top) * scale);
        }, centre);
        assert.equal(result.kind, 'building');
        assert.equal(result.id, 'block-1');
        assert.equal(result.height, 12);
        assert.ok(Math.abs(result.position[2] - 12) < 0.1, `${result.position}`);
        assert.deepEqual(errors, []);
        await page.close();
      });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
