// The page harness the viewer's browser tests share: a page that collects its errors, opened at
/* global window */
// an address and resolved once the volume has drawn.

/** Resolves once the viewer's volume has drawn twice (its frame and transfer function in). */
export function viewerDrawn(page, timeout = 150000) {
  return page.waitForFunction(() => (window.canyonViewer?.volume?._canyonDrawn ?? 0) > 1, {
    timeout,
  });
}

/** A new page at `url` (viewport width × height) once drawn, and the errors it raises. */
export async function openViewer(browser, url, { width = 1200, height = 800 } = {}) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.setViewport({ width, height });
  await page.goto(url);
  await viewerDrawn(page);
  return { page, errors };
}
