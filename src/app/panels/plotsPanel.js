// Time series and vertical profile at the probe (uPlot), below the probe's result in its
// fieldset (the Pin, CSV and NetCDF buttons and the plots, put there here): the value of the
// probed voxel in every frame, the current time marked, its x axis in UTC when the dataset has a
// start time; and the values of its column in the frame shown, height upright, with gaps where
// voxels are missing (buildings). The charts' options are probeCharts.js's. The plots follow the
// 'probe' and 'frame' events. Probes can be pinned (numbered, up to eight) to compare them on the
// same axes, each marked in the 3D view with its number (pinMarkers.js); the numbers of every
// probe shown go out as one long CSV table (probeTable.js) or a CF NetCDF-3 file (probeNetcdf.js).
import { openValues } from '../voxelValues.js';
import { COLOURS, profileChart, timeChart } from '../probeCharts.js';
import { probeTable } from '../probeTable.js';
import { probeNetcdf } from '../probeNetcdf.js';
import { pinMarkers } from './pinMarkers.js';

const byId = (id) => document.getElementById(id);
const MAX_PINS = 8;
const MARKUP = `<div class="row">
  <button id="probe-pin" title="keep this probe on the plots">Pin</button>
  <button id="probe-csv" title="the plots' numbers as one CSV table">CSV</button>
  <button id="probe-netcdf" title="the plots' numbers as a CF NetCDF-3 file">NetCDF</button>
</div>
<div id="plots" hidden>
  <div id="plot-time"></div>
  <div id="plot-profile"></div>
</div>`;

export const plotsPanel = {
  name: 'plots',
  keys: [],
  /**
   * @returns {Promise<{ show(probe): Promise<void>, pin(): void, probes: object[], csv(): string,
   *   netcdf(): Uint8Array, charts: object[] }>}
   */
  async mount({ dataset, base, variable, frameUrls, panels, on }) {
    const [{ default: uPlot }] = await Promise.all([
      import('uplot'),
      import('uplot/dist/uPlot.min.css'),
      import('./plotsPanel.css'),
    ]);
    byId('probe').insertAdjacentHTML('beforeend', MARKUP);
    // the file's own values where the dataset has them (values.zarr), else its codes decoded
    const values = openValues(dataset, base, variable);
    const panel = plots({ uPlot, dataset, variable, frameUrls, values, time: panels.time });
    on('probe', (result) => panel.show(result));
    on('frame', () => panel.frameChanged());
    wireButtons(panel, variable);
    return panel;
  },
};

/**
 * @param {object} options uPlot, dataset, variable (its name), frameUrls, values (openValues's:
 *   the one place the plots and exports read values, and their precision), time (the
 *   TimeControls)
 * @returns {{ show(probe): Promise<void>, pin(): void, probes: object[], csv(): string,
 *   netcdf(): Uint8Array, charts: object[], frameChanged(): void }}
 */
function plots({ uPlot, dataset, variable, frameUrls, values, time }) {
  const all = () => [...panel.probes, ...(panel.current ? [panel.current] : [])];
  const frameIndex = () => Math.min(frameUrls.length - 1, Math.floor(time.position));
  const shown = () => ({
    dataset,
    variable,
    probes: all(),
    frame: frameIndex(),
    quantum: values.quantum,
  });
  const draw = () => {
    for (const chart of panel.charts) chart.destroy();
    panel.charts = drawPlots(uPlot, shown());
  };
  const panel = {
    probes: [],
    current: null,
    /** The two uPlot charts drawn (time series, profile), or none. */
    charts: [],
    markers: pinMarkers({ dataset }),
    /** Computes and draws the series of a probe result (a voxel of the volume or a section). */
    async show(probe) {
      if (!probe?.voxel) return;
      const [i, j, k] = probe.voxel;
      // one column per frame, read in turn (without values.zarr each decodes a whole frame)
      const columns = [];
      for (let t = 0; t < frameUrls.length; t++)
        columns.push(Array.from(await values.column(t, i, j)));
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
    /** The probes shown as one long CSV table (probeTable.js). */
    csv: () => probeTable(shown()),
    /** The probes shown as a CF NetCDF-3 file (probeNetcdf.js). */
    netcdf: () => probeNetcdf({ ...shown(), created: new Date().toISOString() }),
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
function drawPlots(uPlot, input) {
  byId('plots').hidden = input.probes.length === 0;
  if (input.probes.length === 0) return [];
  const width = byId('plots').clientWidth || 360;
  const time = timeChart({ ...input, width, tzDate: uPlot.tzDate });
  const profile = profileChart({ ...input, width });
  return [
    new uPlot(time.options, time.data, byId('plot-time')),
    new uPlot(profile.options, profile.data, byId('plot-profile')),
  ];
}

function wireButtons(panel, variable) {
  byId('probe-pin').addEventListener('click', () => panel.pin());
  byId('probe-csv').addEventListener('click', () =>
    save(new Blob([panel.csv()], { type: 'text/csv' }), `${variable}-probes.csv`),
  );
  byId('probe-netcdf').addEventListener('click', () =>
    save(new Blob([panel.netcdf()], { type: 'application/x-netcdf' }), `${variable}-probes.nc`),
  );
}

/** Saves a blob as a download named `name`. */
function save(blob, name) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}
