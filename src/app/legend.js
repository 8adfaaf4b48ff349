// The colour legend: the transfer function over the window as a colour bar (opacity shown over a
// checkerboard), with ticks in the variable's physical units.
import { decodeValue } from '../shared/valueEncoding.js';

/** About `count` round tick values covering [min, max] (steps of 1, 2 or 5 × 10^n). */
export function niceTicks(min, max, count = 5) {
  return niceTickValues(min, max, count).ticks;
}

function niceTickValues(min, max, count) {
  if (!(max > min)) return { ticks: [min], step: 1 };
  const raw = (max - min) / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw);
  const ticks = [];
  for (let value = Math.ceil(min / step) * step; value <= max + step * 1e-9; value += step)
    ticks.push(Number(value.toFixed(10)));
  return { ticks, step };
}

/**
 * Draws the table's colours for codes [low, high] on `canvas` and writes tick labels into
 * `labels` (an element), in `units`.
 */
export function drawLegend(canvas, labels, table, [low, high], range, units) {
  const context = canvas.getContext('2d');
  const { width, height } = canvas;
  for (let x = 0; x < width; x++) {
    const code = Math.min(255, Math.max(1, Math.round(low + ((x + 0.5) / width) * (high - low))));
    const [r, g, b, a] = table.slice(4 * code, 4 * code + 4);
    for (let y = 0; y < height; y += 6) {
      const light = ((Math.floor(x / 6) + y / 6) & 1) === 0 ? 90 : 60;
      const alpha = Math.max(a / 255, 0.15);
      context.fillStyle = `rgb(${r * alpha + light * (1 - alpha)}, ${g * alpha + light * (1 - alpha)}, ${b * alpha + light * (1 - alpha)})`;
      context.fillRect(x, y, 1, 6);
    }
  }
  const lowValue = decodeValue(Math.max(1, low), range);
  const highValue = decodeValue(Math.min(255, high), range);
  const { ticks, step } = niceTickValues(lowValue, highValue, 5);
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  labels.replaceChildren(
    ...ticks.map((value) => {
      const tick = document.createElement('span');
      tick.className = 'tick';
      tick.style.left = `${((value - lowValue) / (highValue - lowValue)) * 100}%`;
      tick.textContent = `${value.toFixed(decimals)}${units ? ` ${units}` : ''}`;
      return tick;
    }),
  );
}

/** A colour bar's name: its layer, then the variable and its units ("section at 2 m: θ (K)"). */
export function legendName(layer, name, units) {
  return `${layer}: ${name}${units ? ` (${units})` : ''}`;
}

/** A value with as many decimals as a span of that size needs. */
export function formatValue(value, span) {
  const decimals = Math.max(0, Math.min(4, 2 - Math.floor(Math.log10(Math.max(span, 1e-9)))));
  return value.toFixed(decimals);
}
