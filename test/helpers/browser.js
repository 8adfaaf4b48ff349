// Headless Chromium (the system's, through puppeteer-core) on SwiftShader, and a static file
// server for the pages it renders. Tests that need the browser skip, saying how to install it,
// when it is missing.
import fs from 'node:fs';
import { CHROME, launchBrowser, serve } from '../../tools/support/chromium.js';

export { CHROME, launchBrowser, serve };

export const browserSkip = fs.existsSync(CHROME)
  ? false
  : `needs Chromium at ${CHROME}: apt-get install -y chromium (or set CHROME_PATH)`;

/** Counts pixels of a PNG screenshot (RGBA) that differ from a background colour. */
export function coverage(rgba, background, tolerance = 8) {
  let differing = 0;
  for (let p = 0; p < rgba.length; p += 4) {
    if (
      Math.abs(rgba[p] - background[0]) +
        Math.abs(rgba[p + 1] - background[1]) +
        Math.abs(rgba[p + 2] - background[2]) >
      tolerance
    )
      differing++;
  }
  return differing / (rgba.length / 4);
}
