// Time: a jQuery UI slider over the frames, labelled in simulation time, with play/pause, loop,
// speed and smooth playback (the renderer blends two frames in the shader, so playback moves
// continuously between the 30 s outputs instead of jumping).
import $ from './jqueryUi.js';
import { timeLabel } from './timeLabel.js';

export class TimeControls {
  /**
   * @param {HTMLElement} root holding #play, .time-slider, #time-label, #loop, #speed, #smooth
   * @param {object} options times (seconds per frame), startTime, position (frame, fractional),
   *   onChange(position) for every new position
   */
  constructor(root, { times, startTime, position = 0, onChange }) {
    this.times = times;
    this.startTime = startTime;
    this.onChange = onChange;
    this.position = Math.min(position, times.length - 1);
    this.playing = false;
    this.play = root.querySelector('#play');
    this.label = root.querySelector('#time-label');
    this.loop = root.querySelector('#loop');
    this.speed = root.querySelector('#speed');
    this.smooth = root.querySelector('#smooth');
    this.slider = $(root.querySelector('.time-slider')).slider({
      min: 0,
      max: Math.max(0, times.length - 1),
      step: 1,
      value: Math.round(this.position),
      slide: (_, ui) => this.seek(ui.value),
      change: (event, ui) => event.originalEvent && this.seek(ui.value),
    });
    this.play.disabled = times.length < 2;
    this.play.addEventListener('click', () => (this.playing ? this.pause() : this.start()));
    this.update();
  }

  seek(position) {
    this.position = position;
    this.update();
    this.onChange(this.position);
  }

  start() {
    if (this.times.length < 2) return;
    if (this.position >= this.times.length - 1) this.position = 0;
    this.playing = true;
    this.play.textContent = '⏸';
    this.play.setAttribute('aria-label', 'pause');
    let last = performance.now();
    // the playback clock runs continuously; without smoothing the frame shown is its whole part
    let clock = this.position;
    const tick = (now) => {
      if (!this.playing) return;
      // speed: frames (simulation outputs) per second of playback
      // (a frame's timestamp may precede the moment play was pressed: never run backwards)
      clock += (Math.max(0, now - last) / 1000) * Number(this.speed.value);
      last = now;
      const end = this.times.length - 1;
      if (clock >= end) {
        if (this.loop.checked) clock %= end;
        else {
          clock = end;
          this.pause();
        }
      }
      this.position = this.smooth.checked ? clock : Math.floor(clock);
      this.update();
      this.onChange(this.position);
      if (this.playing) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  pause() {
    this.playing = false;
    this.play.textContent = '▶';
    this.play.setAttribute('aria-label', 'play');
    // where playback stopped is a state worth keeping (the address, the histogram)
    this.onChange(this.position);
  }

  update() {
    const index = Math.floor(this.position);
    const fraction = this.position - index;
    const next = Math.min(index + 1, this.times.length - 1);
    const seconds = this.times[index] + fraction * (this.times[next] - this.times[index]);
    this.label.textContent = timeLabel(seconds, this.startTime);
    this.slider.slider('value', Math.round(this.position));
  }
}
