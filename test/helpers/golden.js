// Golden images: a screenshot is compared with test/golden/<name>.png by pixelmatch under the one
// budget in test/golden/budget.json. On a mismatch the actual, expected and diff images go to
// test/output/golden/ and the assertion says where. `npm run goldens` (CANYON_UPDATE_GOLDENS=1)
// writes the screenshots as the new goldens instead.
import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import pixelmatch from 'pixelmatch';
import { REPOSITORY } from './sharedData.js';

const GOLDEN = path.join(REPOSITORY, 'test/golden');
const OUTPUT = path.join(REPOSITORY, 'test/output/golden');
export const BUDGET = JSON.parse(fs.readFileSync(path.join(GOLDEN, 'budget.json'), 'utf8'));
export const UPDATING = process.env.CANYON_UPDATE_GOLDENS === '1';

/**
 * Asserts that a PNG ({ width, height, data }) matches the golden image `name`; `browser` is the
 * browser's version string (puppeteer's browser.version()), recorded when the goldens are made.
 */
export function assertGolden(name, png, browser) {
  const file = path.join(GOLDEN, `${name}.png`);
  if (UPDATING) {
    fs.writeFileSync(file, PNG.sync.write(png));
    if (BUDGET.madeWith !== browser) {
      BUDGET.madeWith = browser;
      fs.writeFileSync(path.join(GOLDEN, 'budget.json'), `${JSON.stringify(BUDGET, null, 2)}\n`);
    }
    return;
  }
  assert.ok(
    fs.existsSync(file),
    `no golden image ${path.relative(REPOSITORY, file)}: look at test/output and run npm run goldens`,
  );
  assertWithinBudget(name, png, PNG.sync.read(fs.readFileSync(file)), browser);
}

/**
 * Asserts that two renders (the one under test, and a golden image or another render of the same
 * scene) differ within the golden budget; on a mismatch the images go to test/output/golden/.
 */
export function assertWithinBudget(name, png, expected, browser) {
  assert.deepEqual(
    [png.width, png.height],
    [expected.width, expected.height],
    `${name}: the render is ${png.width}×${png.height}, its golden ${expected.width}×${expected.height}`,
  );
  const diff = new PNG({ width: png.width, height: png.height });
  const differing = pixelmatch(png.data, expected.data, diff.data, png.width, png.height, {
    threshold: BUDGET.threshold,
  });
  const ratio = differing / (png.width * png.height);
  const sameBrowser = browser === BUDGET.madeWith;
  const budget = sameBrowser ? BUDGET.maxDifferingRatio : BUDGET.otherBrowserRatio;
  if (ratio <= budget) return;
  fs.mkdirSync(OUTPUT, { recursive: true });
  fs.writeFileSync(path.join(OUTPUT, `${name}-actual.png`), PNG.sync.write(png));
  fs.writeFileSync(path.join(OUTPUT, `${name}-expected.png`), PNG.sync.write(expected));
  fs.writeFileSync(path.join(OUTPUT, `${name}-diff.png`), PNG.sync.write(diff));
  assert.fail(
    `${name}: ${differing} pixels (${(ratio * 100).toFixed(2)} %) differ from the golden image, over the budget of ${(budget * 100).toFixed(2)} %${sameBrowser ? '' : ` for a browser other than ${BUDGET.madeWith} (this is ${browser})`}; see ${path.relative(REPOSITORY, OUTPUT)}/${name}-{actual,expected,diff}.png (npm run goldens accepts the new render)`,
  );
}
