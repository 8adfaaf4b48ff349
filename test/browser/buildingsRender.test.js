// Renders the buildings converted from each real city with a plain x3dom page in headless
// Chromium (SwiftShader) and checks that the picture shows them: screenshots are written to
// test/output/ for a person to look at.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { runTool } from '../helpers/runTool.js';
import { temporaryFolder } from '../helpers/temporary.js';
import { REPOSITORY, sharedData } from '../helpers/sharedData.js';
import { browserSkip, coverage, launchBrowser, serve } from '../helpers/browser.js';
import { readDatasetJson } from '../../tools/io/datasetReader.js';
import { buildingsPage } from '../helpers/buildingsPage.js';

const folder = temporaryFolder();
const output = path.join(REPOSITORY, 'test/output');
const WIDTH = 640;
const HEIGHT = 480;
const BACKGROUND = [255, 255, 255];

const CITIES = [
  ['manhattan', 'shapefile/nyc_lower_manhattan/buildings.shp', ['--height-unit', 'ft']],
  ['berlin', 'citygml/Berlin_Moabit_1Bldg_v2.gml', []],
  ['citygml4j', 'citygml/citygml4j_LOD2_Buildings_v100.gml', []],
  ['delft-lod1-gml', 'citygml/delft_3dfier_lod1_topocity.gml', []],
  ['zurich', 'cityjson/zurich_subset_lod2.json', []],
  ['delft-cityjson', 'cityjson/delft.json', []],
  ['multi-lod', 'cityjson/multi_lod.json', []],
  ['den-haag', 'cityjson/DH_01_subs.city.json', []],
];

test('each real city renders as buildings in x3dom', { skip: browserSkip }, async (t) => {
  fs.mkdirSync(output, { recursive: true });
  const browser = await launchBrowser();
  try {
    for (const [name, relative, args] of CITIES) {
      const data = sharedData(relative);
      await t.test(name, { skip: data.skip }, async () => {
        const out = path.join(folder, name);
        const result = runTool('tools/convert.js', [
          '--quiet',
          '--out',
          out,
          '--buildings',
          data.file,
          ...args,
        ]);
        assert.equal(result.code, 0, result.stderr);
        const dataset = readDatasetJson(out);
        fs.writeFileSync(
          path.join(out, 'index.html'),
          buildingsPage(dataset, fs.readFileSync(path.join(out, 'buildings.x3d'), 'utf8'), {
            width: WIDTH,
            height: HEIGHT,
            background: BACKGROUND,
          }),
        );
        const server = await serve({
          '/x3dom/': path.join(REPOSITORY, 'node_modules/x3dom'),
          '/data/': out,
          '/': out,
        });
        try {
          const tab = await browser.newPage();
          const errors = [];
          tab.on('pageerror', (error) => errors.push(error.message));
          await tab.setViewport({ width: WIDTH, height: HEIGHT });
          await tab.goto(`${server.origin}/index.html`);
          await tab.waitForFunction('window.buildingsLoaded === true', { timeout: 60000 });
          // let x3dom draw the loaded inline, twice to be sure
          await tab.evaluate(
            () =>
              new Promise((resolve) =>
                requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(resolve, 500))),
              ),
          );
          const file = path.join(output, `buildings-${name}.png`);
          await tab.screenshot({ path: file, clip: { x: 0, y: 0, width: WIDTH, height: HEIGHT } });
          await tab.close();
          assert.deepEqual(errors, []);
          const png = PNG.sync.read(fs.readFileSync(file));
          const covered = coverage(png.data, BACKGROUND);
          assert.ok(
            covered > 0.01,
            `${name}: buildings cover ${(covered * 100).toFixed(1)} % of the picture (see ${file})`,
          );
        } finally {
          await server.close();
        }
      });
    }
  } finally {
    await browser.close();
  }
});
