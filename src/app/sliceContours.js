// Isolines and building outlines over the slice view's map (d3-contour): lines of equal value at
// round steps of the variable, and the outlines of the missing cells (the buildings' footprints
// at that level), drawn as SVG over the slice, north up as the slice is.
import { contours } from 'd3-contour';
import { contourPath } from './contourPath.js';
import { niceTicks } from './legend.js';

const SVG = 'http://www.w3.org/2000/svg';

/**
 * @param {SVGSVGElement} svg laid over the slice's canvas
 * @param {Float32Array} values the level's values, i + nx j (j = 0 the southern row), NaN missing
 * @param {number[]} range the values shown, [low, high]
 * @returns {{ thresholds: number[], lines: number }} what was drawn
 */
export function drawContours(svg, values, [nx, ny], range) {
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
  const thresholds = niceTicks(range[0], range[1], 8).filter((t) => t > range[0] && t < range[1]);
  const lines = contours().size([nx, ny]).thresholds(thresholds)(image);
  for (const line of lines) {
    if (line.coordinates.length === 0) continue;
    svg.appendChild(path(line, 'isoline', `${line.value}`));
  }
  const [outline] = contours().size([nx, ny]).thresholds([0.5])(missing);
  if (outline.coordinates.length > 0) svg.appendChild(path(outline, 'footprint', 'building'));
  return { thresholds, lines: lines.filter((line) => line.coordinates.length > 0).length };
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
