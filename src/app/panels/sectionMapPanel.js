// The section map beside the 3D view (its fieldset, made here): the horizontal section (or,
// when only the vertical one is on, the vertical one) as a 2D map, in the same colours as the
// plane in the scene and with its own colour bar (the sections' range and map, in the
// variable's units), isolines at round values with their values printed along them and the
// buildings' footprints (sliceContours.js), the wind at the section's height as arrows with a
// reference arrow (windQuiver.js, when the dataset has a vector variable), the cell under the
// last probe ringed, axes in metres (x east, y north, or the grid's axes when it is turned) and
// the value under the pointer in the variable's units. It draws the sections of each 'sections'
// event (sectionPanel.js), so it follows the time and the section's moves, and rings the cell of
// each 'probe' event.
import { drawContours } from '../sliceContours.js';
import { drawLegend, niceTicks } from '../legend.js';
import { windQuiver } from '../windQuiver.js';
import { drawQuiver, drawQuiverKey } from '../quiverSvg.js';

const byId = (id) => document.getElementById(id);
// at most 320 pixels high, and 40 % of a short window
const maxHeight = () => Math.min(320, 0.4 * window.innerHeight);
// a vertical section is far wider than high: its heights are stretched to a quarter of the width
const LEAST_ASPECT = 1 / 4;
const MARKUP = `<fieldset id="section-map-box" hidden>
  <legend id="section-map-title">Section</legend>
  <div id="section-map">
    <div id="section-map-y" class="section-map-axis"></div>
    <div id="section-map-plot">
      <canvas id="section-map-image" aria-label="the section as a map"></canvas>
      <svg id="section-map-lines" aria-label="isolines and building footprints" xmlns="http://www.w3.org/2000/svg"></svg>
      <svg id="section-map-wind" aria-label="the wind at the section's height" xmlns="http://www.w3.org/2000/svg"></svg>
      <div id="section-map-labels" aria-label="the isolines' values"></div>
      <div id="section-map-probe" title="the probe" hidden></div>
    </div>
    <div></div>
    <div id="section-map-x" class="section-map-axis"></div>
  </div>
  <div id="section-map-bar">
    <div id="section-map-bar-name" class="legend-name"></div>
    <canvas id="section-map-colours" width="360" height="10" aria-label="the section's colour bar"></canvas>
    <div id="section-map-ticks"></div>
  </div>
  <div id="section-map-key" hidden>
    <svg id="section-map-key-arrow" xmlns="http://www.w3.org/2000/svg" aria-label="the reference arrow"></svg>
    <span id="section-map-key-speed"></span>
  </div>
  <output id="section-map-readout"></output>
</fieldset>`;

export const sectionMapPanel = {
  name: 'sectionMap',
  keys: [],
  /** @returns {Promise<object>} the map's handle (see `sectionMap` below) */
  async mount({ dataset, variable, sidebar, on }) {
    await import('./sectionMapPanel.css');
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    const panel = sectionMap({ dataset, variable });
    on('probe', (result) => panel.probe(result));
    on('sections', (sections) => panel.draw(sections));
    return panel;
  },
};

/** The map's elements, by their role. */
function mapParts() {
  const ids = {
    box: 'box',
    title: 'title',
    map: '',
    plot: 'plot',
    image: 'image',
    lines: 'lines',
    wind: 'wind',
    labels: 'labels',
    marker: 'probe',
    x: 'x',
    y: 'y',
    barName: 'bar-name',
    colours: 'colours',
    ticks: 'ticks',
    key: 'key',
    keyArrow: 'key-arrow',
    keySpeed: 'key-speed',
    readout: 'readout',
  };
  return Object.fromEntries(
    Object.entries(ids).map(([role, id]) => [role, byId(id ? `section-map-${id}` : 'section-map')]),
  );
}

/**
 * @param {object} options dataset, variable (its name)
 * @returns {{ draw(sections: object): void, probe(result: object | null): void, current: object
 *   | null, frame: number | null, probeCell: number[] | null, contours: object | null, quiver:
 *   object | null }} current: the section drawn; contours: what drawContours drew (its labels);
 *   quiver: windQuiver's arrows, or null
 */
function sectionMap({ dataset, variable }) {
  const units = dataset.variables[variable].units ?? '';
  const parts = mapParts();
  const panel = { current: null, frame: null, probed: null, probeCell: null };
  Object.assign(panel, { contours: null, quiver: null });
  const place = () => {
    panel.probeCell = panel.current && panel.probed ? cellOf(panel.current, panel.probed) : null;
    parts.marker.hidden = !panel.probeCell;
    if (!panel.probeCell) return;
    const [c, r] = panel.probeCell;
    parts.marker.style.left = `${((c + 0.5) / panel.current.width) * 100}%`;
    parts.marker.style.bottom = `${((r + 0.5) / panel.current.height) * 100}%`;
  };
  panel.draw = ({ frame, horizontal, vertical, colours }) => {
    const shown = horizontal ?? vertical;
    panel.current = shown;
    panel.frame = frame;
    parts.box.hidden = !shown;
    if (!shown) return;
    [parts.image.width, parts.image.height] = [shown.width, shown.height];
    parts.image.getContext('2d').putImageData(shown.image, 0, 0);
    const { stretch, pixels } = layout(parts, shown, dataset.grid.rotation ?? 0);
    parts.lines.setAttribute('preserveAspectRatio', 'none');
    panel.contours = drawContours(
      parts.lines,
      shown.values,
      [shown.width, shown.height],
      shown.range,
      {
        labels: parts.labels,
        pixels: [pixels[0] / shown.width, pixels[1] / shown.height],
      },
    );
    panel.quiver = quiver(parts, shown, dataset.grid, pixels);
    colourBar(parts, colours, variable, units);
    // (the CSS draws the lines dark over the diverging map's white)
    parts.map.dataset.map = colours.map;
    parts.title.textContent = title(shown, stretch);
    place();
  };
  panel.probe = (result) => {
    panel.probed = result?.position ?? null;
    place();
  };
  parts.plot.addEventListener('mousemove', (event) => {
    if (!panel.current) return;
    const box = parts.plot.getBoundingClientRect();
    const fraction = [
      (event.clientX - box.left) / box.width,
      1 - (event.clientY - box.top) / box.height,
    ];
    parts.readout.textContent = readout(panel.current, fraction, units);
  });
  parts.plot.addEventListener('mouseleave', () => (parts.readout.textContent = HINT));
  parts.readout.textContent = HINT;
  return panel;
}

const HINT = 'Point at the map for the value there.';

/**
 * Sizes the plot to the panel's width (its metres' shape, heights stretched where a vertical
 * section would be a sliver) and writes the axes' ticks; returns the heights' stretch and the
 * plot's size in pixels.
 */
function layout(parts, shown, rotation) {
  const [[u0, u1], [v0, v1]] = shown.extent;
  const width = Math.max(120, parts.map.clientWidth - parts.y.offsetWidth);
  const aspect = (v1 - v0) / (u1 - u0);
  const shape = shown.kind === 'vertical' ? Math.max(aspect, LEAST_ASPECT) : aspect;
  const height = Math.min(maxHeight(), width * shape);
  const plotWidth = height / shape;
  parts.plot.style.width = `${plotWidth}px`;
  parts.plot.style.height = `${height}px`;
  parts.x.style.width = `${plotWidth}px`;
  // (a turned grid's x and y are its own axes, not east and north)
  const [east, north] = rotation ? ['x', 'y'] : ['x east', 'y north'];
  const names =
    shown.kind === 'vertical' ? [shown.axis === 0 ? north : east, 'height'] : [east, north];
  ticks(parts.x, [u0, u1], `${names[0]} (m)`, 'left');
  ticks(parts.y, [v0, v1], `${names[1]} (m)`, 'bottom');
  return { stretch: shape / aspect, pixels: [plotWidth, height] };
}

/** Tick labels at round metres along [low, high], the axis's name last. */
function ticks(axis, [low, high], name, side) {
  const count = side === 'left' ? 5 : 4;
  const labels = niceTicks(low, high, count).map((value) => {
    const tick = document.createElement('span');
    tick.className = 'tick';
    tick.style[side] = `${((value - low) / (high - low)) * 100}%`;
    tick.textContent = String(value);
    return tick;
  });
  const caption = document.createElement('span');
  caption.className = 'axis-name';
  caption.textContent = name;
  axis.replaceChildren(...labels, caption);
}

/**
 * The wind's arrows over a horizontal section that carries its wind, and the reference arrow;
 * none otherwise. Returns windQuiver's result, or null.
 */
function quiver(parts, shown, grid, [plotWidth]) {
  const wind = shown.kind === 'horizontal' ? shown.wind : null;
  parts.wind.hidden = !wind;
  parts.key.hidden = !wind;
  if (!wind) return null;
  const spacing = grid.spacing.slice(0, 2);
  const arrows = windQuiver(wind.u, wind.v, {
    size: [shown.width, shown.height],
    spacing,
    mapWidth: plotWidth,
  });
  drawQuiver(parts.wind, arrows, shown.extent, spacing);
  const [[u0, u1]] = shown.extent;
  const pixelsPerMetre = plotWidth / (u1 - u0);
  parts.key.hidden = !(arrows.reference > 0);
  drawQuiverKey(parts.keyArrow, arrows.reference * arrows.metresPerSpeed * pixelsPerMetre);
  parts.keySpeed.textContent = `${arrows.reference} m/s, the wind at the section's height (every ${arrows.stride} cells)`;
  return arrows;
}

/** The map's colour bar: the sections' own range and map, ticks in the variable's units. */
function colourBar(parts, colours, variable, units) {
  const over = colours.map === 'RdBu_r' ? ', symmetric about 0' : '';
  parts.barName.textContent = `${variable}${units ? ` (${units})` : ''}: the sections' 2nd–98th percentile in this frame${over}`;
  if (Number.isNaN(colours.range[0])) {
    parts.colours.getContext('2d').clearRect(0, 0, parts.colours.width, parts.colours.height);
    return parts.ticks.replaceChildren('no values: all missing');
  }
  drawLegend(parts.colours, parts.ticks, colours.table, [1, 255], colours.range, units);
}

/** What the map shows, honestly: the height asked, and the layers (or cells) it comes from. */
function title(shown, stretch) {
  const { rule, lower, upper, centres } = shown.sample;
  const [cells, at] =
    shown.kind === 'horizontal'
      ? ['layer', `Section at ${shown.metres} m`]
      : ['cell', `Vertical section across ${shown.axis === 0 ? 'x' : 'y'} at ${shown.metres} m`];
  const metres = (value) => Number(value.toFixed(2));
  const from = {
    centre: ` (${cells} ${lower}'s centre)`,
    between: `, interpolated between ${cells}s ${lower} and ${upper} (centres ${metres(centres[0])} and ${metres(centres[1])} m)`,
    below: `: ${cells} ${lower} as it is, below its centre (${metres(centres[0])} m)`,
    above: `: ${cells} ${lower} as it is, above its centre (${metres(centres[0])} m)`,
  }[rule];
  const stretched = stretch > 1.05 ? `, heights × ${Number(stretch.toPrecision(2))}` : '';
  return `${at}${from}${shown.kind === 'vertical' ? stretched : ''}`;
}

/** The cell [column, row from the bottom] of the section a grid point (metres) falls in. */
function cellOf(shown, [x, y, z]) {
  const [u, v] = shown.kind === 'horizontal' ? [x, y] : shown.axis === 0 ? [y, z] : [x, z];
  const [[u0, u1], [v0, v1]] = shown.extent;
  const c = Math.floor(((u - u0) / (u1 - u0)) * shown.width);
  const r = Math.floor(((v - v0) / (v1 - v0)) * shown.height);
  if (c < 0 || r < 0 || c >= shown.width || r >= shown.height) return null;
  return [c, r];
}

/** What lies under the pointer (fractions of the plot, from its bottom left). */
function readout(shown, [fu, fv], units) {
  const c = Math.min(shown.width - 1, Math.max(0, Math.floor(fu * shown.width)));
  const r = Math.min(shown.height - 1, Math.max(0, Math.floor(fv * shown.height)));
  const [[u0, u1], [v0, v1]] = shown.extent;
  const [u, v] = [u0 + fu * (u1 - u0), v0 + fv * (v1 - v0)].map((m) => Math.round(m));
  const where =
    shown.kind === 'horizontal'
      ? `x ${u} m, y ${v} m`
      : `${shown.axis === 0 ? 'y' : 'x'} ${u} m, ${v} m above the ground`;
  const value = shown.values[c + shown.width * r];
  if (Number.isNaN(value)) return `${where}: building`;
  return `${where}: ${Number(value.toPrecision(5))} ${units}`.trim();
}
