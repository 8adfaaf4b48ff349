// The frames of the variable shown, fetched in the background (frames.js) with their count in
// the footer (#frames-progress, in index.html) and their failures in one banner line. Its
// handle, the Frames, gives each frame's histogram (the transfer function's editor shows the
// one of the frame shown).
import { Frames } from '../frames.js';
import { banner } from './banner.js';

const byId = (id) => document.getElementById(id);

export const framesPanel = {
  name: 'frames',
  keys: [],
  /** @returns {Frames} */
  mount({ dataset, frameUrls }) {
    let firstFailure = null;
    const frames = new Frames(
      frameUrls,
      (loaded, total, failure) => {
        if (failure) {
          firstFailure ??= failure;
          banner(
            `${frames.failed.length} of ${total} frames failed: first ${firstFailure}`,
            'error',
            'frames',
          );
        }
        byId('frames-progress').textContent =
          loaded < total ? `frames ${loaded}/${total}` : `${total} frames loaded`;
      },
      dataset.atlas,
    );
    frames.prefetch();
    return frames;
  },
};
