// Every frame source answers to its bounds before it allocates (issue 21, items 2 to 5): a gzip
// chunk inflating to a gigabyte, a zstd chunk declaring one, a chunk_shape of 1024³ for an 8³
// array, a Blosc/LZ4 chunk whose match runs a gigabyte past its block, and a ".png" frame that is
// an NRRD gzip declaring 512³ voxels, or 64³ whose data inflates to a gigabyte. Each is opened in
// the viewer as a user would; the tab's memory (the browser's processes, sampled) stays within
// MEMORY_BOUND of what it was, a timer in the page keeps ticking, and the banner names the file
// and why it was refused.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser, serve } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { temporaryFolder } from '../helpers/temporary.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';
import { supported, watchMemory } from '../helpers/processMemory.js';
import { bloscMatchBomb, bombStore, gzipBomb, nrrdGzip, zstdBomb } from '../helpers/bombs.js';

// what the page may grow by while it refuses a bomb (each bomb, unbounded, takes a gigabyte or more)
const MEMORY_BOUND = 256 * 2 ** 20;
// the longest the page's thread may be held (a timer of 50 ms)
const LONGEST_GAP = 1500;
const CHUNK = 8 * 8 * 8 * 4;

function writeBombs(folder) {
  const gzip = gzipBomb();
  const stores = {
    gzip: bombStore(folder, 'gzip', { codecs: [{ name: 'gzip' }], chunk: gzip }),
    zstd: bombStore(folder, 'zstd', { codecs: [{ name: 'zstd' }], chunk: zstdBomb() }),
    'chunk-shape': bombStore(folder, 'shape', {
      chunkShape: [1024, 1024, 1024],
      codecs: [{ name: 'gzip' }],
      chunk: null,
    }),
    blosc: bombStore(folder, 'blosc', {
      codecs: [{ name: 'blosc' }],
      chunk: bloscMatchBomb(CHUNK),
    }),
  };
  const variant = smallDatasetVariants(folder);
  const frame = (dataset) => dataset.variables.temperature.frames[0];
  let framePath;
  variant('nrrd-sizes', (dataset) => (framePath = frame(dataset)));
  fs.writeFileSync(path.join(folder, 'nrrd-sizes', framePath), nrrdGzip([512, 512, 512], gzip));
  variant('nrrd-inflate', () => {});
  fs.writeFileSync(path.join(folder, 'nrrd-inflate', framePath), nrrdGzip([64, 64, 64], gzip));
  return { stores, framePath };
}

const BOMBS = [
  [
    'a gzip chunk inflating to 1 GiB',
    'gzip.zarr',
    /theta\/c\/0\/0\/0: its gzip data inflates past 2 KiB|inflates past 2048 bytes/,
  ],
  [
    'a zstd chunk declaring 1 GiB',
    'zstd.zarr',
    /theta\/c\/0\/0\/0: its zstd frame declares 1073741824 bytes where the chunk holds 2048/,
  ],
  [
    'a chunk_shape of 1024³ for an 8³ array',
    'shape.zarr',
    /theta\/zarr\.json: a chunk of 1024 × 1024 × 1024 would decode to 4 GiB/,
  ],
  [
    'a Blosc/LZ4 match running past its block',
    'blosc.zarr',
    /theta\/c\/0\/0\/0: LZ4: the block gives more than 2048 bytes/,
  ],
];

test(
  'frame sources are bounded before they allocate',
  { skip: browserSkip, timeout: 300000 },
  async (t) => {
    const folder = temporaryFolder();
    const { framePath } = writeBombs(folder);
    const vite = await startVite();
    const data = await serve({ '/': folder });
    const browser = await launchBrowser();
    // opens `dataset` (a folder of the data server), says yes to its site, and waits for the banner
    const refused = async (dataset) => {
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      await page.evaluateOnNewDocument(() => {
        const ticks = { last: performance.now(), longest: 0 };
        globalThis.__ticks = ticks;
        setInterval(() => {
          const now = performance.now();
          ticks.longest = Math.max(ticks.longest, now - ticks.last);
          ticks.last = now;
        }, 50);
      });
      await page.goto(
        `${vite.origin}/?dataset=${encodeURIComponent(`${data.origin}/${dataset}/`)}`,
      );
      await page.waitForSelector('#banner .confirm-origin button', { timeout: 60000 });
      const memory = supported ? watchMemory(browser.process().pid) : null;
      await page.evaluate(() => {
        globalThis.__ticks.longest = 0;
        globalThis.__ticks.last = performance.now();
        [...document.querySelectorAll('.confirm-origin button')]
          .find((button) => button.textContent === 'Open it')
          .click();
      });
      await page.waitForFunction(
        () => {
          // the banner (the dataset refused) or the scene's overlay (a frame refused)
          const errors = document.querySelectorAll('#banner .error, .canyon-errors > div');
          return [...errors].some((error) => error.textContent.trim());
        },
        { timeout: 120000 },
      );
      const used = memory?.stop();
      const { text, longest } = await page.evaluate(() => ({
        text: [...document.querySelectorAll('#banner, .canyon-errors')]
          .map((box) => box.textContent)
          .join(' '),
        longest: globalThis.__ticks.longest,
      }));
      await page.close();
      return { text, longest, grown: used ? used.peak - used.start : 0, errors };
    };
    const check = ({ text, longest, grown }, expected) => {
      assert.match(text, expected);
      assert.ok(longest < LONGEST_GAP, `the page's thread was held for ${Math.round(longest)} ms`);
      assert.ok(grown < MEMORY_BOUND, `the browser grew by ${Math.round(grown / 2 ** 20)} MiB`);
    };
    try {
      for (const [name, store, expected] of BOMBS)
        await t.test(`${name} is refused, naming the file`, async () =>
          check(await refused(store), expected),
        );
      await t.test(
        'a ".png" frame that is an NRRD declaring 512³ voxels is refused from its header',
        async () =>
          check(
            await refused('nrrd-sizes'),
            new RegExp(
              `${framePath.replace(/[./]/g, '\\$&')}.*sizes 512 × 512 × 512 are more than the 67108864 voxels`,
            ),
          ),
      );
      await t.test(
        'a ".png" frame that is an NRRD of 64³ whose gzip inflates to 1 GiB stops at 64³',
        async () =>
          check(
            await refused('nrrd-inflate'),
            /its gzip data inflates past 256 KiB|inflates past 262144 bytes/,
          ),
      );
    } finally {
      await browser.close();
      await data.close();
      await vite.close();
    }
  },
);
