// The page harness the viewer's browser tests share: a page that collects its errors, opened at
/* global window, document, requestAnimationFrame */
// an address and resolved once the volume has drawn.

/** Resolves once the viewer's volume has drawn twice (its frame and transfer function in). */
export function viewerDrawn(page, timeout = 150000) {
  return page.waitForFunction(() => (window.canyonViewer?.volume?.drawStats?.draws ?? 0) > 1, {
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

/** The viewer's 3D view (a PNG: { width, height, data }), its overlays put aside, once redrawn. */
export async function viewerPicture(page) {
  await page.evaluate(async () => {
    // (the colour bars and the map furniture over it are tested on their own)
    for (const id of ['legend-box', 'furniture']) {
      const overlay = document.getElementById(id);
      if (overlay) overlay.style.visibility = 'hidden';
    }
    const volume = window.canyonViewer.volume;
    const drawn = volume.drawStats?.draws;
    volume._nameSpace.doc.needRender = true;
    for (let n = 0; n < 100 && volume.drawStats?.draws === drawn; n++)
      await new Promise((resolve) => requestAnimationFrame(resolve));
  });
  const { PNG } = await import('pngjs');
  return PNG.sync.read(await (await page.$('#scene canvas')).screenshot({ type: 'png' }));
}

/** How many pixels of two pictures differ by more than `tolerance` in a channel. */
export function differingPixels(actual, expected, tolerance = 2) {
  let differing = 0;
  for (let n = 0; n < actual.data.length; n += 4)
    if ([0, 1, 2].some((c) => Math.abs(actual.data[n + c] - expected.data[n + c]) > tolerance))
      differing++;
  return differing;
}

/** Resolves once the viewer's streamed volume has every brick in view at the level it needs. */
export function bricksComplete(page, timeout = 120000) {
  return page.waitForFunction(
    () => window.canyonViewer?.volume?.drawStats?.detail?.bricks?.complete,
    {
      timeout,
    },
  );
}
