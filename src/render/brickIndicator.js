// The small line over the scene that says how a streamed volume stands (issue 12): its bricks
// resident on the GPU and loading, the levels of detail drawn (0 the grid's own), and whether
// every brick in view has reached the level the view needs. One line per volume, in the
// corner of its X3D element, updated as it draws and hidden once the view is complete (the
// picture is then the finished one, for figures and screenshots); `data-complete` says which.

import { overlayBox } from './sceneOverlay.js';

const lines = new WeakMap();

/** Shows (or, with no detail, says it waits for) a volume's bricks. */
export function showBrickIndicator(x3dElem, volume, detail) {
  if (!x3dElem || typeof document === 'undefined') return;
  let line = lines.get(volume);
  if (!line?.isConnected) {
    const box = overlayBox(
      x3dElem,
      'canyon-bricks',
      { 'aria-live': 'polite' },
      'left:8px;bottom:8px;font-size:11px;background:rgba(20,30,40,.6);padding:2px 6px;border-radius:3px',
    );
    line = document.createElement('div');
    box.appendChild(line);
    lines.set(volume, line);
  }
  const text = detail ? describe(detail) : 'bricks: waiting for the coarsest level';
  if (line.textContent !== text) line.textContent = text;
  const complete = Boolean(detail?.bricks.complete);
  line.dataset.complete = String(complete);
  line.hidden = complete;
  line.parentElement.hidden = [...line.parentElement.children].every((other) => other.hidden);
}

function describe({ levels: [coarsest, finest], bricks }) {
  const level = coarsest === finest ? `level ${finest}` : `levels ${coarsest}–${finest}`;
  const state = bricks.complete ? 'all in view at full detail' : `${bricks.loading} loading`;
  return `bricks: ${bricks.resident} resident, ${state} · ${level} · ${Math.round(bricks.gpuBytes / 2 ** 20)} MB`;
}
