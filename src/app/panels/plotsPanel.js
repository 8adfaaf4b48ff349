// Time series and vertical profile at the probe (uPlot), below the probe's result in its
// fieldset (the Pin and CSV buttons and the plots, put there here): the value of the probed
// voxel in every frame, the current time marked, and the values of its column in the frame shown
// against the height above the ground, with gaps where voxels are missing (buildings). The plots
// follow the 'probe' and 'frame' events. Probes can be pinned (numbered, up to eight) to compare
// them on the same axes, each marked in the 3D view with its number (pinMarkers.js); the numbers
// go out as CSV.
import { decodeValue } from '../../shared/valueEncoding.js';
import { layerCentre } from '../../shared/levels.js';
import { frameVolume } from '../frameVolume.js';
import { pinMarkers } from './pinMarkers.js';

const byId = (id) => document.getElementById(id);
const MAX_PINS = 8;
// light axes on the dark panel, the value axis wide enough for '1013.25'
const AXES = [
  { stroke: '#bbb', grid: { stroke: '#333' } },
  { stroke: '#bbb', grid: { stroke: '#333' }, size: 64 },
];
const COLOURS = [
  '#f2c14e',
  '#5fa8d3',
  '#e4572e',
  '#76b041',
  '#c879ff',
  '#ffffff',
  '#17bebb',
  '#f78764',
];
const MARKUP = `<div class="row">
  <button id="probe-pin" title="keep this probe on the plots">Pin</button>
  <button id="probe-csv" title="the plots' numbers as CSV">CSV</button>
</div>
<div id="plots" hidden>
  <div id="plot-time"></div>
  <div id="plot-profile"></div>
</div>`;

export const plotsPanel = {
  name: 'plots',
  keys: [],
  /** @returns {Promise<{ show(probe): Promise<void>, pin(): void, probes: object[], csv(): string }>} */
  async mount({ dataset, variable, frameUrls, panels, on }) {
    const [{ default: uPlot }] = await Promise.all([
      import('uplot'),
      import('uplot/dist/uPlot.min.css'),
      import('./plotsPanel.css'),
    ]);
    byId('probe').insertAdjacentHTML('beforeend', MARKUP);
    const panel = plots({ uPlot, dataset, variable, frameUrls, time: panels.time });
    on('probe', (result) => panel.show(result));
    on('frame', () => panel.frameChanged());
    wireButtons(panel, variable);
    return panel;
  },
};

/**
 * @param {object} options uPlot, dataset, variable (its name), frameUrls, time (the TimeControls)
 * @returns {{ show(probe): Promise<void>, pin(): void, probes: object[], csv(): string, frameChanged(): void }}
 */
function plots({ uPlot, dataset, variable, frameUrls, time }) {
  const entry = dataset.variables[variable];
  const nz = dataset.grid.dimensions[2];
  const heights = Array.from({ length: nz }, (_, k) => layerCentre(dataset.grid, k));
  // every frame's codes are needed once per probe: decoded one at a time, a few kept
  const columnsOf = async (url, voxels) => {
    const columns = voxels.map((column) => ({ column }));
    const frame = await frameVolume(url, dataset.atlas, dataset.grid.dimensions, columns);
    return voxels.map(([i, j]) =>
      heights.map((_, k) => decodeValue(frame.code(i, j, k), entry.range)),
    );
  };
  const all = () => [...panel.probes, ...(panel.current ? [panel.current] : [])];
  const frameIndex = () => Math.min(frameUrls.length - 1, Math.floor(time.position));
  let charts = [];
  const draw = () => {
    for (const chart of charts) chart.destroy();
    charts = drawPlots(uPlot, all(), { dataset, variable, entry, heights, frame: frameIndex() });
  };
  const panel = {
    probes: [],
    current: null,
    markers: pinMarkers({ dataset }),
    /** Computes and draws the series of a probe result (a voxel of the volume). */
    async show(probe) {
      if (probe?.kind !== 'volume') return;
      const [i, j, k] = probe.voxel;
      const columns = [];
      for (const url of frameUrls) columns.push((await columnsOf(url, [[i, j]]))[0]);
      panel.current = {
        voxel: [i, j, k],
        position: probe.position,
        series: columns.map((column) => column[k]),
        columns,
      };
      draw();
    },
    /** Keeps the current probe on the plots, numbered. */
    pin() {
      if (!panel.current || panel.probes.length >= MAX_PINS) return;
      panel.probes.push(panel.current);
      panel.current = null;
      // (pinned probes come first on the plots: pin n has series n's colour)
      panel.markers.show(
        panel.probes.map(({ position }, n) => ({ position, colour: COLOURS[n % COLOURS.length] })),
      );
      draw();
    },
    /** The numbers of the plots: per frame its time and each probe's value; then each profile. */
    csv: () => csvText(all(), dataset.times, heights, frameIndex()),
  };
  // the frame shown moved: its mark and profile follow
  let drawnFrame = frameIndex();
  panel.frameChanged = () => {
    if (frameIndex() === drawnFrame) return;
    drawnFrame = frameIndex();
    draw();
  };
  return panel;
}

/** The two plots of the probes shown (none: the plots hidden), as uPlot charts. */
function drawPlots(uPlot, shown, { dataset, variable, entry, heights, frame }) {
  byId('plots').hidden = shown.length === 0;
  if (shown.length === 0) return [];
  const units = entry.units ? ` (${entry.units})` : '';
  const series = shown.map((probe, n) => ({
    label: `${n + 1}: ${probe.voxel.join(', ')}`,
    stroke: COLOURS[n % COLOURS.length],
    spanGaps: false,
  }));
  const width = byId('plots').clientWidth || 360;
  return [
    new uPlot(
      {
        width,
        height: 160,
        title: `${variable}${units} over time`,
        scales: { x: { time: false }, y: { range: padded } },
        axes: AXES,
        series: [{ label: 't (s)' }, ...series],
        hooks: { draw: [(chart) => markTime(chart, dataset.times[frame])] },
      },
      [dataset.times, ...shown.map((probe) => probe.series)],
      byId('plot-time'),
    ),
    new uPlot(
      {
        width,
        height: 160,
        title: `${variable}${units} against height (m), frame ${frame}`,
        scales: { x: { time: false }, y: { range: padded } },
        axes: AXES,
        series: [{ label: 'z (m)' }, ...series],
      },
      [heights, ...shown.map((probe) => probe.columns[frame].map(gap))],
      byId('plot-profile'),
    ),
  ];
}

/** The CSV of the probes shown: per frame its time and each probe's value; then each profile. */
function csvText(shown, times, heights, frame) {
  const name = (probe, n) => `probe ${n + 1} (${probe.voxel.join(' ')})`;
  const rows = [['time (s)', ...shown.map(name)].join(',')];
  times.forEach((seconds, t) =>
    rows.push([seconds, ...shown.map((probe) => csvNumber(probe.series[t]))].join(',')),
  );
  rows.push('', [`height (m), frame ${frame}`, ...shown.map(name)].join(','));
  heights.forEach((height, k) =>
    rows.push([height, ...shown.map((probe) => csvNumber(probe.columns[frame][k]))].join(',')),
  );
  return `${rows.join('\n')}\n`;
}

function wireButtons(panel, variable) {
  byId('probe-pin').addEventListener('click', () => panel.pin());
  byId('probe-csv').addEventListener('click', () => {
    const link = document.createElement('a');
    link.href = URL.createObjectURL(new Blob([panel.csv()], { type: 'text/csv' }));
    link.download = `${variable}-probes.csv`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  });
}

/** The values' own range, a little wider (a steady value is not drawn against zero). */
function padded(chart, min, max) {
  const pad = (max - min) * 0.1 || Math.abs(max) * 1e-4 || 1;
  return [min - pad, max + pad];
}

/** NaN (missing) as a gap in the plot. */
function gap(value) {
  return Number.isNaN(value) ? null : value;
}

function csvNumber(value) {
  return Number.isNaN(value) ? '' : String(value);
}

/** A vertical line at the current time. */
function markTime(chart, seconds) {
  const x = chart.valToPos(seconds, 'x', true);
  const { ctx, bbox } = chart;
  ctx.save();
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.6)';
  ctx.setLineDash([4, 4]);
  ctx.beginPath();
  ctx.moveTo(x, bbox.top);
  ctx.lineTo(x, bbox.top + bbox.height);
  ctx.stroke();
  ctx.restore();
}
