// The time (the footer's #play, .time-slider, #time-label, #loop, #speed and #smooth, in
// index.html): the slider over the frames with playback, the volume shown at its position
// (blended between two frames when smooth). Each new position is the 'frame' event. The
// address: `t` (the frame, fractional when blended).
import { numberParam, round } from '../addressKeys.js';

const byId = (id) => document.getElementById(id);

export const timePanel = {
  name: 'time',
  keys: [
    {
      name: 't',
      defaults: { time: 0 },
      parse(query, state, problems) {
        state.time = numberParam(query, 't', (value) => value >= 0, problems) ?? state.time;
      },
      format: ({ time }) => (time ? [['t', String(round(time, 3))]] : []),
    },
  ],
  /** @returns {Promise<import('../timeControls.js').TimeControls>} */
  async mount({ dataset, frameUrls, scene, state, current, share, emit }) {
    const { TimeControls } = await import('../timeControls.js');
    const { volume } = scene;
    volume.setFrames(frameUrls);
    const show = (at) => {
      const index = Math.floor(at);
      volume.setFrame(index, at - index);
    };
    const time = new TimeControls(byId('time'), {
      times: dataset.times ?? frameUrls.map((_, n) => n),
      startTime: dataset.startTime ?? null,
      position: state.time,
      onChange: (at) => {
        show(at);
        current.time = at;
        emit('frame', { position: at, playing: time.playing });
        if (!time.playing) share();
      },
    });
    show(time.position);
    return time;
  },
};
