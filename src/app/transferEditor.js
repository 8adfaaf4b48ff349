// The transfer-function editor of the seed paper's interface: 18 vertical jQuery UI sliders, one
// per control point, each setting its point's opacity and carrying its colour (a colour input
// under it); the first and last are fixed at codes 0 and 255, the sixteen between spread over the
// window-level range, a jQuery UI range slider under them. Each point is labelled in physical
// units, and the histogram of the current frame lies behind the sixteen.
import $ from './jqueryUi.js';
import './transferEditor.css';
import { drawHistogram } from './histogram.js';
import { formatValue } from './legend.js';
import { decodeValue } from '../shared/valueEncoding.js';
import { POINT_COUNT, pointCodes, tableFromPoints } from '../shared/transferPoints.js';

const hex = (point) =>
  `#${point
    .slice(0, 3)
    .map((v) => Math.round(v).toString(16).padStart(2, '0'))
    .join('')}`;
const rgb = (text) => [1, 3, 5].map((at) => parseInt(text.slice(at, at + 2), 16));

export class TransferEditor {
  /**
   * @param {HTMLElement} root where the editor is built
   * @param {object} options points, window, range (physical values of codes 1 and 255), units,
   *   onChange(editor) after every change
   */
  constructor(root, { points, window, range, units, onChange }) {
    this.points = points.map((point) => [...point]);
    this.window = [...window];
    this.range = range;
    this.units = units;
    this.onChange = onChange;
    this.counts = null;
    root.classList.add('tf-editor');
    root.innerHTML = `<div class="tf-points">
  <canvas class="tf-histogram" width="640" height="120" aria-hidden="true"></canvas>
</div>
<div class="tf-window"><span class="tf-window-label">Window</span><div class="tf-window-slider"></div><output class="tf-window-value"></output></div>`;
    const row = root.querySelector('.tf-points');
    this.histogramCanvas = row.querySelector('.tf-histogram');
    this.sliders = [];
    this.colours = [];
    this.labels = [];
    for (let n = 0; n < POINT_COUNT; n++) {
      const fixed = n === 0 || n === POINT_COUNT - 1;
      const cell = document.createElement('div');
      cell.className = `tf-point${fixed ? ' tf-fixed' : ''}`;
      cell.innerHTML = `<div class="tf-slider" data-point="${n}"></div><input type="color" class="tf-colour" aria-label="colour of point ${n}" /><span class="tf-code"></span>`;
      row.appendChild(cell);
      const slider = $(cell.querySelector('.tf-slider')).slider({
        orientation: 'vertical',
        min: 0,
        max: 255,
        value: this.points[n][3],
        slide: (_, ui) => this.setOpacity(n, ui.value),
        change: (event, ui) => event.originalEvent && this.setOpacity(n, ui.value),
      });
      const colour = cell.querySelector('.tf-colour');
      colour.value = hex(this.points[n]);
      colour.addEventListener('input', () => {
        this.points[n].splice(0, 3, ...rgb(colour.value));
        this.changed();
      });
      this.sliders.push(slider);
      this.colours.push(colour);
      this.labels.push(cell.querySelector('.tf-code'));
    }
    this.windowSlider = $(root.querySelector('.tf-window-slider')).slider({
      range: true,
      min: 1,
      max: 254,
      values: this.window,
      slide: (_, ui) => this.updateWindow(ui.values),
      change: (event, ui) => event.originalEvent && this.updateWindow(ui.values),
    });
    this.windowValue = root.querySelector('.tf-window-value');
    this.refresh();
  }

  get table() {
    return tableFromPoints(this.points, this.window);
  }

  setOpacity(n, value) {
    this.points[n][3] = value;
    this.changed();
  }

  updateWindow(values) {
    if (values[1] <= values[0]) return;
    this.window = [...values];
    this.refresh();
    this.changed();
  }

  /** Replaces points and (when given) window, as a loaded preset does. */
  load(points, window = null) {
    this.points = points.map((point) => [...point]);
    if (window) this.window = [...window];
    this.points.forEach((point, n) => {
      this.sliders[n].slider('value', point[3]);
      this.colours[n].value = hex(point);
    });
    this.windowSlider.slider('values', this.window);
    this.refresh();
    this.changed();
  }

  setHistogram(counts) {
    this.counts = counts;
    drawHistogram(this.histogramCanvas, counts, this.window);
  }

  /** Labels (physical values of the points) and histogram for the current window. */
  refresh() {
    const codes = pointCodes(this.window);
    const span = decodeValue(255, this.range) - decodeValue(1, this.range);
    codes.forEach((code, n) => {
      const value = decodeValue(Math.min(255, Math.max(1, code)), this.range);
      this.labels[n].textContent = n === 0 ? 'missing' : formatValue(value, span);
      this.labels[n].title = `code ${code.toFixed(1)}: ${value} ${this.units ?? ''}`;
    });
    const [low, high] = this.window.map((code) => decodeValue(code, this.range));
    this.windowValue.textContent = `${formatValue(low, high - low)} – ${formatValue(high, high - low)} ${this.units ?? ''}`;
    drawHistogram(this.histogramCanvas, this.counts, this.window);
  }

  changed() {
    this.onChange?.(this);
  }
}
