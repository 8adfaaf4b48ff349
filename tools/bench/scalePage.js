// The scale benchmark's page script (tools/bench/scaleBench.js), loaded into the render
// benchmark's page (render.html: renderPage.js builds the scene of ?dataset= with the bench view
// and transfer function) before the page's own scripts run: it watches every animation frame from the page's start for the volume's first draw
// and for the moment its detail is complete, and draws timed frames still or orbiting.
// Complete: every brick in view at its chosen level once the renderer reports bricks
// (`drawStats.detail.bricks.complete`), else the whole-level loader's level === finest; a dataset
// of PNG atlases has no detail (null) and is complete at its first draw. Times are ms since the
// navigation started (performance.now()).
/* global document, requestAnimationFrame */
import { Navigation } from '../../src/app/navigation.js';
import { orbit } from '../../src/app/cameraMoves.js';

const volume = () => document.getElementById('volume')?._x3domNode;

/** Whether the volume's detail is complete (see the header). */
export function detailComplete(detail) {
  if (!detail) return true;
  return detail.bricks?.complete ?? detail.level === detail.finest;
}

const times = { firstImage: null, complete: null };
globalThis.scaleTimes = times;
const watch = () => {
  const node = volume();
  if (node && (node.drawStats?.draws ?? 0) >= 1) {
    times.firstImage ??= performance.now();
    if (times.complete === null && detailComplete(node.drawStats?.detail))
      times.complete = performance.now();
  }
  if (times.complete === null) requestAnimationFrame(watch);
};
requestAnimationFrame(watch);

/** What the volume reports now: draws, its detail, and the JS heap. */
globalThis.scaleState = () => {
  const node = volume();
  return {
    drawn: node?.drawStats?.draws ?? 0,
    detail: node?.drawStats?.detail ?? null,
    heapBytes: performance.memory?.usedJSHeapSize ?? null,
  };
};

/**
 * Draws `count` timed frames with the render benchmark's runBench (renderPage.js): still (the
 * same view redrawn) or orbiting (the camera turned `step` radians about its target before each
 * draw, as a drag would). Returns its median and p95 ms.
 */
globalThis.scaleFrames = (count, orbiting, step = 0.05) => {
  if (!orbiting) return globalThis.runBench(count);
  const element = document.getElementById('scene');
  const doc = element.runtime.canvas.doc;
  const navigation = new Navigation(element, {});
  const render = doc.render;
  doc.render = function (...args) {
    navigation.setCamera(orbit(navigation.camera(), step));
    return render.apply(this, args);
  };
  try {
    return globalThis.runBench(count);
  } finally {
    doc.render = render;
  }
};
