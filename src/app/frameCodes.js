// The codes of a frame as the viewer's tools read them (the probe, the plots, the sections and
// their map): fetched and decoded once for all of them, the few last used kept, so a probe after
// a section move or a drag over one frame costs no second decode. Codes are one byte per voxel,
// i + nx (j + ny k), as the dataset contract lays them out, from the frame's source
// (src/frames/: an atlas's pixels, a store's grid level).
import { frameSource } from '../frames/index.js';

// the time series reads every frame in turn; the others mostly the frame shown and its neighbours
const KEPT = 4;
const kept = new Map();

/** A promise of the codes of the frame at `url` (an atlas of the dataset's `atlas` layout). */
export function frameCodes(url, atlas) {
  if (kept.has(url)) {
    const codes = kept.get(url);
    // most recently used last
    kept.delete(url);
    kept.set(url, codes);
    return codes;
  }
  const codes = decode(url, atlas);
  // a failure is said to the caller once, and tried again next time
  codes.catch(() => kept.delete(url));
  kept.set(url, codes);
  while (kept.size > KEPT) kept.delete(kept.keys().next().value);
  return codes;
}

function decode(url, atlas) {
  return frameSource(url).codes(url, atlas);
}
