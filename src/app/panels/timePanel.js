// The time panel: the frames fetched in the background with their count in the footer (failures
// in one banner line), the time slider with playback, and the histogram of the frame shown.
import { TimeControls } from '../timeControls.js';
import { Frames } from '../frames.js';
import { banner } from './banner.js';

const byId = (id) => document.getElementById(id);

/**
 * @param {object} options frameUrls, atlas (dataset.json's: the size each frame must have),
 *   times, startTime, position (from the address), volume (the VolumeData node), wind (its
 *   node, or null), editor (for the histogram), onChange(position, playing)
 * @returns {{ time: TimeControls, frames: Frames }}
 */
export function timePanel({
  frameUrls,
  atlas,
  times,
  startTime,
  position,
  volume,
  wind,
  editor,
  onChange,
}) {
  volume.setFrames(frameUrls);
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
    atlas,
  );
  frames.prefetch();
  let histogramFrame = -1;
  const show = (at) => {
    const index = Math.floor(at);
    volume.setFrame(index, at - index);
    wind?.setFrame(index, 0);
    if (index === histogramFrame) return;
    histogramFrame = index;
    frames.histogram(index).then(
      (counts) => editor.setHistogram(counts),
      (error) => {
        editor.setHistogram(null);
        // a frame that loaded but does not fit the atlas is said; one that failed is already
        if (/pixels, but dataset\.json/.test(error.message))
          banner(error.message, 'error', 'frame-size');
      },
    );
  };
  const time = new TimeControls(byId('time'), {
    times,
    startTime,
    position,
    onChange: (at) => {
      show(at);
      onChange(at, time.playing);
    },
  });
  show(time.position);
  return { time, frames };
}
