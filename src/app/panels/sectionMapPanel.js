// The section map beside the 3D view (its fieldset, made here): the horizontal section (or,
// when only the vertical one is on, the vertical one) as a 2D map, in the same colours as the
// plane in the scene, with isolines and the buildings' footprints (sliceContours.js), the cell
// under the last probe ringed, axes in metres and the value under the pointer in the variable's
// units. It draws the sections of each 'sections' event (sectionPanel.js), so it follows the
// time and the section's moves, and rings the cell of each 'probe' event.
import { drawContours } from '../sliceContours.js';
import { niceTicks } from '../legend.js';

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
      <div id="section-map-probe" title="the probe" hidden></div>
    </div>
    <div></div>
    <div id="section-map-x" class="section-map-axis"></div>
  </div>
  <output id="section-map-readout"></output>
</fieldset>`;

export const sectionMapPanel = {
  name: 'sectionMap',
  keys: [],
  /** @returns {Promise<{ draw(sections: object): void, probe(result: object | null): void, current: object | null, frame: number | null }>} */
  async mount({ dataset, variable, sidebar, on }) {
    await import('./sectionMapPanel.css');
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    const panel = sectionMap({ dataset, variable });
    on('probe', (result) => panel.probe(result));
    on('sections', (sections) => panel.draw(sections));
    return panel;
  },
};

/**
 * @param {object} options dataset, variable (its name)
 * @returns {{ draw(sections: object): void, probe(result: object | null): void, current: object | null, frame: number | null }}
 */
function sectionMap({ dataset, variable }) {
  const units = dataset.variables[variable].units ?? '';
  const parts = {
    box: byId('section-map-box'),
    title: byId('section-map-title'),
    map: byId('section-map'),
    plot: byId('section-map-plot'),
    image: byId('section-map-image'),
    lines: byId('section-map-lines'),
    marker: byId('section-map-probe'),
    x: byId('section-map-x'),
    y: byId('section-map-y'),
    readout: byId('section-map-readout'),
  };
  const panel = { current: null, frame: null, probed: null, probeCell: null };
  const place = () => {
    panel.probeCell = panel.current && panel.probed ? cellOf(panel.current, panel.probed) : null;
    parts.marker.hidden = !panel.probeCell;
    if (!panel.probeCell) return;
    const [c, r] = panel.probeCell;
    parts.marker.style.left = `${((c + 0.5) / panel.current.width) * 100}%`;
    parts.marker.style.bottom = `${((r + 0.5) / panel.current.height) * 100}%`;
  };
  panel.draw = ({ frame, horizontal, vertical }) => {
    const shown = horizontal ?? vertical;
    panel.current = shown;
    panel.frame = frame;
    parts.box.hidden = !shown;
    if (!shown) return;
    [parts.image.width, parts.image.height] = [shown.width, shown.height];
    parts.image.getContext('2d').putImageData(shown.image, 0, 0);
    parts.lines.setAttribute('preserveAspectRatio', 'none');
    drawContours(parts.lines, shown.values, [shown.width, shown.height], shown.range);
    const stretch = layout(parts, shown);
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
 * section would be a sliver), writes the axes' ticks and returns the heights' stretch.
 */
function layout(parts, shown) {
  const [[u0, u1], [v0, v1]] = shown.extent;
  const width = Math.max(120, parts.map.clientWidth - parts.y.offsetWidth);
  const aspect = (v1 - v0) / (u1 - u0);
  const shape = shown.kind === 'vertical' ? Math.max(aspect, LEAST_ASPECT) : aspect;
  const height = Math.min(maxHeight(), width * shape);
  const plotWidth = height / shape;
  parts.plot.style.width = `${plotWidth}px`;
  parts.plot.style.height = `${height}px`;
  parts.x.style.width = `${plotWidth}px`;
  const names = shown.kind === 'vertical' ? [shown.axis === 0 ? 'y' : 'x', 'height'] : ['x', 'y'];
  ticks(parts.x, [u0, u1], `${names[0]} (m)`, 'left');
  ticks(parts.y, [v0, v1], `${names[1]} (m)`, 'bottom');
  return shape / aspect;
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

function title(shown, stretch) {
  if (shown.kind === 'horizontal') return `Section at ${shown.metres} m (layer ${shown.layer})`;
  const stretched = stretch > 1.05 ? `, heights × ${Number(stretch.toPrecision(2))}` : '';
  return `Vertical section across ${shown.axis === 0 ? 'x' : 'y'} at ${shown.metres} m${stretched}`;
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
