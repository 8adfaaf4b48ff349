// The wind panel (its fieldset, made here): the streamlines' seeding (plane at a height, grid,
// random; how many; how far apart) set on the StreamLineFlowStyle, the lines following the
// time, and after each frame's lines the count, the time and the speed legend in m/s
// (#wind-legend-box, in the view's #legend-box of index.html). The address: `seeds`.
import { drawLegend, legendName } from '../legend.js';
import { viridis } from '../../shared/colorMap.js';

const byId = (id) => document.getElementById(id);

const MARKUP = `<fieldset id="wind-controls">
  <legend>Wind streamlines</legend>
  <div class="wind-row">
    <label>seeds
      <select id="wind-seeding">
        <option value="plane" selected>plane at a height</option>
        <option value="grid">grid</option>
        <option value="random">random</option>
      </select></label>
    <label>height <input id="wind-height" type="number" min="0" step="0.5" value="2" /> m</label>
    <label>count <input id="wind-count" type="number" min="1" max="2000" step="10" value="150" /></label>
    <label>spacing
      <input id="wind-separation" type="number" min="1" max="50" step="1" value="8" />
      voxels</label>
  </div>
  <p id="wind-status"></p>
</fieldset>`;

/** The inputs: element id, StreamLineFlowStyle field, key in the address's seeding. */
const CONTROLS = [
  ['wind-seeding', 'seeding', 'kind'],
  ['wind-height', 'height', 'height'],
  ['wind-count', 'count', 'count'],
  ['wind-separation', 'separation', 'separation'],
];

const SEEDINGS = ['plane', 'grid', 'random'];
/**
 * What the viewer integrates at most for a link (its wind inputs allow the same): an address
 * asking for more is capped, with a warning, so a shared link cannot freeze the page.
 */
export const SEEDING_LIMITS = Object.freeze({
  height: [0, 1000],
  count: [1, 2000],
  separation: [1, 50],
});

/**
 * The address's seeding: kind (plane, grid, random), height (m), count, separation (voxels); null
 * for the inputs' own.
 */
const SEEDS_KEY = {
  name: 'seeds',
  defaults: { seeding: null },
  parse: parseSeeding,
  format: ({ seeding }) =>
    seeding
      ? [['seeds', [seeding.kind, seeding.height, seeding.count, seeding.separation].join(',')]]
      : [],
};

export const windPanel = {
  name: 'wind',
  keys: [SEEDS_KEY],
  async mount({ dataset, base, scene, sidebar, state, current, share, panels, on }) {
    await import('./windPanel.css');
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    const [name, variable] =
      Object.entries(dataset.variables).find(([, v]) => v.kind === 'vector') ?? [];
    wireWind({
      wind: scene.wind,
      variable,
      name,
      frameUrls: variable?.frames?.map((frame) => new URL(frame, base).href) ?? [],
      frame: Math.floor(panels.time.position),
      seeding: state.seeding,
      onChange: (seeding) => {
        current.seeding = seeding;
        share();
      },
      on,
    });
    return null;
  },
};

function parseSeeding(query, state, problems) {
  if (!query.has('seeds')) return;
  const [kind, ...numbers] = query.get('seeds').split(',');
  const [height, count, separation] = numbers.map(Number);
  if (!(SEEDINGS.includes(kind) && height >= 0 && count >= 1 && separation > 0)) {
    problems.push(
      `seeds=${query.get('seeds')} is not "kind,height,count,separation" (kind plane, grid or random); using the default seeding`,
    );
    return;
  }
  state.seeding = { kind, height, count, separation };
  for (const [name, [low, high]] of Object.entries(SEEDING_LIMITS)) {
    const value = state.seeding[name];
    const capped = Math.min(high, Math.max(low, value));
    if (capped === value) continue;
    state.seeding[name] = capped;
    problems.push(
      `seeds: ${name} ${value} is beyond the viewer's ${low}..${high}; using ${capped}`,
    );
  }
}

/**
 * @param {object} options wind (the wind VolumeData element, or null), variable (the dataset's
 *   vector variable), frameUrls, frame, seeding (from the address), onChange(seeding), on (the
 *   panels' events: the lines follow 'frame')
 */
function wireWind({ wind, variable, name, frameUrls, frame, seeding, onChange, on }) {
  byId('wind-controls').hidden = !wind;
  if (!wind) return;
  const node = wind._x3domNode;
  node.setFrames(frameUrls);
  node.setFrame(frame, 0);
  on('frame', ({ position }) => node.setFrame(Math.floor(position), 0));
  const windStyle = byId('windStyle');
  for (const [id, field, key] of CONTROLS) {
    const input = byId(id);
    if (seeding) input.value = String(seeding[key]);
    windStyle.setAttribute(field, input.value);
    input.addEventListener('change', () => {
      windStyle.setAttribute(field, input.value);
      byId('wind-status').textContent = 'integrating…';
      onChange(
        Object.fromEntries(
          CONTROLS.map(([other, , name]) => [
            name,
            name === 'kind' ? byId(other).value : Number(byId(other).value),
          ]),
        ),
      );
    });
  }
  const heightFollows = () =>
    (byId('wind-height').disabled = byId('wind-seeding').value !== 'plane');
  heightFollows();
  byId('wind-seeding').addEventListener('change', heightFollows);
  showLines(wind, variable, name);
}

/** The line count, time and speed legend each time a frame's lines are in. */
function showLines(wind, variable, name) {
  byId('wind-legend-name').textContent = legendName('streamlines', `${name} speed`, variable.units);
  const table = new Uint8Array(1024);
  for (let code = 1; code < 256; code++) table.set([...viridis((code - 1) / 254), 255], 4 * code);
  const show = (lines) => {
    byId('wind-status').textContent =
      `${lines.lines} lines, integrated in ${lines.seconds.toFixed(2)} s`;
    byId('wind-legend-box').hidden = false;
    drawLegend(
      byId('wind-legend'),
      byId('wind-legend-ticks'),
      table,
      [1, 255],
      lines.range,
      variable.units ?? '',
    );
  };
  wind.addEventListener('streamlines', ({ detail }) => show(detail));
  if (wind._x3domNode.streamlines) show(wind._x3domNode.streamlines);
}
