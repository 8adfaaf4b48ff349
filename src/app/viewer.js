// The viewer page: opens a dataset folder (?dataset=URL, default the sample), draws one of its
// scalar variables as a volume with its buildings and wind, and gives the seed paper's controls
// (18-point transfer function with window level, global opacity, light factor, time with
// playback, navigation buttons) plus layers, a variable picker, colour legends in physical units,
// the histogram behind the editor, presets, and an address that reopens the same view. This file
// opens the dataset and its scene, then mounts the panels (src/app/panels/index.js lists them and
// says what their context holds) one after the other on one context.
import { queryToState, stateToQuery } from './urlState.js';
import { gridHeight } from '../shared/levels.js';
import { openPageDataset } from './datasetLoader.js';
import { banner, status } from './panels/banner.js';
import { openScene } from './panels/scenePanel.js';
import { PANELS } from './panels/index.js';
import { blendsSecond } from '../shared/viewStyles.js';
import { variableFrames } from '../shared/dataset/frames.js';
import { defaultVariable } from '../shared/usualFields.js';

const byId = (id) => document.getElementById(id);

/** "250 × 250 × 25 voxels of 4 × 4 × 4 m", or with uneven layers "… of 1 × 1 m, 30 uneven layers up to 985 m". */
function gridSummary(grid) {
  const metres = (value) => String(Number(value.toPrecision(4)));
  const [dx, dy, dz] = grid.spacing.map(metres);
  const cells = `${grid.dimensions.join(' × ')} voxels`;
  if (!Array.isArray(grid.levels)) return `${cells} of ${dx} × ${dy} × ${dz} m`;
  return `${cells} of ${dx} × ${dy} m, ${grid.dimensions[2]} uneven layers up to ${metres(gridHeight(grid))} m`;
}

/**
 * The scalar to show: the address's, else the dataset's usual field (θ or temperature first, never
 * a cloud fraction or mask while anything else exists: defaultVariable), with a warning for an
 * address's that is not there. The picker keeps the dataset's own order (the converter's, as the
 * user listed the variables): only the first choice is ranked.
 */
function chooseVariable(dataset, wanted, base) {
  const scalars = Object.keys(dataset.variables).filter(
    (name) => dataset.variables[name].kind === 'scalar',
  );
  if (scalars.length === 0)
    throw new Error(`${base}dataset.json has no scalar variable to draw as a volume`);
  const variable = scalars.includes(wanted) ? wanted : defaultVariable(dataset);
  if (wanted && wanted !== variable)
    banner(`the dataset has no scalar variable "${wanted}"; showing ${variable}`, 'warning');
  return { scalars, variable };
}

/** The second variable of the address, if it is another of the scalars (else null, said). */
function chooseSecond(scalars, variable, wanted) {
  if (!wanted) return null;
  if (scalars.includes(wanted) && wanted !== variable) return wanted;
  banner(
    `with=${wanted} is not another scalar variable of the dataset; showing ${variable} alone`,
    'warning',
  );
  return null;
}

/** The address's dataset opened, its variables chosen and its scene made. */
async function openView(state) {
  const { base, dataset } = await openPageDataset(state.dataset, {
    banner: byId('banner'),
    ranges: state.ranges,
    loading: (folder) => status(`Loading ${new URL('dataset.json', folder)}…`),
  });
  const { scalars, variable } = chooseVariable(dataset, state.variable, base);
  const chosen = chooseSecond(scalars, variable, state.second);
  // the second variable is drawn where the view style blends one in
  const second = blendsSecond(state.style) ? chosen : null;
  byId('dataset-name').textContent = dataset.name ?? base.href;
  document.title = `Canyon: ${dataset.name ?? 'dataset'}`;
  const scene = await openScene(dataset, base, {
    variable,
    second,
    style: state.style,
    iso: state.iso,
    camera: state.camera,
    hidden: state.hidden,
    exaggerate: state.exaggerate,
  });
  return { base, dataset, scalars, variable, chosen, second, scene };
}

/** The context the panels mount on (src/app/panels/index.js says what each member is). */
function panelContext(state, { chosen, ...view }) {
  const { base, dataset, variable } = view;
  let shareTimer = null;
  const listeners = new Map();
  const context = {
    ...view,
    entry: dataset.variables[variable],
    // the variable's frames: PNG atlases, or frames of the dataset's Zarr store
    frameUrls: variableFrames(dataset, variable).map((frame) => new URL(frame, base).href),
    sidebar: byId('panel'),
    state,
    current: { ...state, variable, second: chosen },
    panels: {},
    share() {
      clearTimeout(shareTimer);
      shareTimer = setTimeout(() => {
        const query = stateToQuery(context.current);
        history.replaceState(null, '', query ? `?${query}` : location.pathname);
      }, 150);
    },
    reopen(changes) {
      const query = stateToQuery({ ...context.current, ...changes });
      location.search = query ? `?${query}` : '';
    },
    on(event, listener) {
      if (!listeners.has(event)) listeners.set(event, []);
      listeners.get(event).push(listener);
    },
    emit(event, payload) {
      return Promise.all((listeners.get(event) ?? []).map((listener) => listener(payload)));
    },
  };
  return context;
}

/**
 * window.canyonViewer, the page's handle for its tests (and a console), made here only: the
 * dataset, the scene's first style and volume nodes, the state the address keeps, and the
 * mounted panels' handles under the names the tests know: editor (transfer), editorB (second:
 * null without a second variable), time, navigation (camera), frames, probe, plots, figure
 * (export), movie (record), section, sectionMap and detail.
 */
function viewerHandle({ dataset, scene, panels, current }) {
  return {
    dataset,
    editor: panels.transfer,
    editorB: panels.second,
    time: panels.time,
    navigation: panels.camera,
    style: scene.style,
    volume: scene.volume,
    frames: panels.frames,
    probe: panels.probe,
    plots: panels.plots,
    figure: panels.export,
    movie: panels.record,
    section: panels.section,
    sectionMap: panels.sectionMap,
    detail: panels.detail,
    state: current,
  };
}

async function main() {
  const { state, problems } = queryToState(location.search);
  for (const problem of problems) banner(problem, 'warning');
  const context = panelContext(state, await openView(state));
  for (const panel of PANELS) context.panels[panel.name] = (await panel.mount(context)) ?? null;
  const count = context.frameUrls.length;
  status(`${gridSummary(context.dataset.grid)}, ${count} frame${count === 1 ? '' : 's'}`);
  window.canyonViewer = viewerHandle(context);
}

main().catch((error) => {
  banner(error.message);
  status('');
});
