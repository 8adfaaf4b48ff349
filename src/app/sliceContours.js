// Isolines and building outlines over a map of a level or section (d3-contour): lines of equal
// value at round steps of the variable, and the outlines of the missing cells (the buildings'
// footprints at that level), drawn as SVG over the picture, north up as it is; and, when asked,
// the lines' values printed along them at a few places (contourLabels.js), as HTML over the map
// so that they stay upright and unstretched whatever the SVG's scale.
import { contours } from 'd3-contour';
import { contourPath } from './contourPath.js';
import { contourLabels } from './contourLabels.js';
import { niceTicks } from './legend.js';

const SVG = 'http://www.w3.org/2000/svg';

/**
 * @param {SVGSVGElement} svg laid over the slice's canvas
 * @param {Float32Array} values the level's values, i + nx j (j = 0 the southern row), NaN missing
 * @param {number[]} range the values shown, [low, high]
 * @param {{ labels?: HTMLElement, pixels?: number[] }} [options] labels: an element laid over
 *   the map to hold the lines' values (class isoline-label, each with data-value); pixels: the
 *   map's pixels per cell [across, down] as it is shown
 * @returns {{ thresholds: number[], lines: number, labels: object[] }} what was drawn (labels:
 *   contourLabels.js's)
 */
export function drawContours(svg, values, [nx, ny], range, { labels, pixels } = {}) {
  svg.setAttribute('viewBox', `0 0 ${nx} ${ny}`);
  svg.replaceChildren();
  // image order (row 0 the northern row), as d3-contour reads a grid
  const image = new Float64Array(nx * ny);
  const missing = new Float64Array(nx * ny);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) {
      const value = values[i + nx * j];
      image[(ny - 1 - j) * nx + i] = value;
      missing[(ny - 1 - j) * nx + i] = Number.isNaN(value) ? 1 : 0;
    }
  const { ticks, step } = thresholdsOf(range);
  const thresholds = ticks;
  const lines = contours().size([nx, ny]).thresholds(thresholds)(image);
  const drawn = lines.filter((line) => line.coordinates.length > 0);
  for (const line of drawn) svg.appendChild(path(line, 'isoline', `${line.value}`));
  const [outline] = contours().size([nx, ny]).thresholds([0.5])(missing);
  if (outline.coordinates.length > 0) svg.appendChild(path(outline, 'footprint', 'building'));
  const placed = labels
    ? placeLabels(labels, drawn, {
        size: [nx, ny],
        missing: (i, j) => missing[j * nx + i] === 1,
        pixels,
        text: (value) => value.toFixed(Math.max(0, -Math.floor(Math.log10(step) + 1e-9))),
      })
    : [];
  return { thresholds, lines: drawn.length, labels: placed };
}

/** The round values between the ends of `range` (about 8) and their step. */
function thresholdsOf([low, high]) {
  const ticks = niceTicks(low, high, 8).filter((t) => t > low && t < high);
  return { ticks, step: ticks.length > 1 ? ticks[1] - ticks[0] : Math.abs(ticks[0] ?? 1) || 1 };
}

/** Writes the lines' labels into `element` (percent of the map, rotated along the lines). */
function placeLabels(element, lines, options) {
  const [nx, ny] = options.size;
  const placed = contourLabels(lines, options);
  element.replaceChildren(
    ...placed.map(({ value, text, x, y, angle }) => {
      const label = document.createElement('span');
      label.className = 'isoline-label';
      label.dataset.value = String(value);
      label.textContent = text;
      label.style.left = `${(x / nx) * 100}%`;
      label.style.top = `${(y / ny) * 100}%`;
      label.style.transform = `translate(-50%, -50%) rotate(${angle.toFixed(1)}deg)`;
      return label;
    }),
  );
  return placed;
}

function path(multiPolygon, className, title) {
  const element = document.createElementNS(SVG, 'path');
  element.setAttribute('d', contourPath(multiPolygon));
  element.setAttribute('class', className);
  element.dataset.value = title;
  const label = document.createElementNS(SVG, 'title');
  label.textContent = title;
  element.appendChild(label);
  return element;
}
