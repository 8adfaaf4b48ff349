// The golden-image check itself: within budget passes, over budget fails and leaves the actual,
// expected and diff images to look at.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { assertGolden, BUDGET, UPDATING } from './golden.js';
import { REPOSITORY } from './sharedData.js';

test(
  'a render over the budget fails and writes actual, expected and diff',
  { skip: UPDATING },
  () => {
    const golden = PNG.sync.read(fs.readFileSync(path.join(REPOSITORY, 'test/golden/figure2.png')));
    const same = { width: golden.width, height: golden.height, data: Buffer.from(golden.data) };
    assertGolden('figure2', same, BUDGET.madeWith);
    // paint a block of 5 % of the pixels white
    const changed = { ...same, data: Buffer.from(golden.data) };
    const side = Math.round(Math.sqrt(0.05 * golden.width * golden.height));
    for (let y = 0; y < side; y++)
      for (let x = 0; x < side; x++)
        changed.data.fill(255, 4 * (y * golden.width + x), 4 * (y * golden.width + x) + 4);
    assert.throws(
      () => assertGolden('figure2', changed, BUDGET.madeWith),
      /figure2: \d+ pixels \(\d\.\d\d %\) differ from the golden image, over the budget of 0\.20 %/,
    );
    for (const kind of ['actual', 'expected', 'diff'])
      assert.ok(fs.existsSync(path.join(REPOSITORY, `test/output/golden/figure2-${kind}.png`)));
    assert.throws(
      () => assertGolden('figure2', { width: 2, height: 2, data: Buffer.alloc(16) }, 'x'),
      /the render is 2×2, its golden 500×500/,
    );
  },
);
