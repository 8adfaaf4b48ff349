// The viewer page: opens a dataset folder (?dataset=URL, default the sample), draws one of its
// scalar variables as a volume with its buildings and wind, and gives the seed paper's controls
// (18-point transfer function with window level, global opacity, light factor, time with
// playback, navigation buttons) plus layers, a variable picker, colour legends in physical units,
// the histogram behind the editor, presets, and an address that reopens the same view. This file
// only wires the panels (src/app/panels/, one file each) to the dataset and the address.
import { queryToState, stateToQuery, DEFAULT_STATE } from './urlState.js';
import { gridHeight } from '../shared/levels.js';
import { openPageDataset } from './datasetLoader.js';
import { banner, status } from './panels/banner.js';
import { openScene } from './panels/scenePanel.js';
import { transferPanel } from './panels/transferPanel.js';
import { appearancePanel } from './panels/appearancePanel.js';
import { timePanel } from './panels/timePanel.js';
import { windPanel } from './panels/windPanel.js';
import { layersPanel, variablePicker } from './panels/layersPanel.js';
import { secondPanel, secondPicker } from './panels/secondPanel.js';
import { stylePanel } from './panels/stylePanel.js';
import { detailPanel } from './panels/detailPanel.js';
import { blendsSecond } from '../shared/viewStyles.js';
import { variableFrames } from '../shared/dataset/frames.js';
import { cameraPanel } from './panels/cameraPanel.js';
import { probePanel } from './panels/probePanel.js';
import { plotsPanel } from './panels/plotsPanel.js';
import { exportPanel } from './panels/exportPanel.js';
import { recordPanel } from './panels/recordPanel.js';
import { sectionPanel } from './panels/sectionPanel.js';
import { sectionMapPanel } from './panels/sectionMapPanel.js';
import { saveFunction, savedFunction } from './savedFunctions.js';

const byId = (id) => document.getElementById(id);

/** "250 × 250 × 25 voxels of 4 × 4 × 4 m", or with uneven layers "… of 1 × 1 m, 30 uneven layers up to 985 m". */
function gridSummary(grid) {
  const metres = (value) => String(Number(value.toPrecision(4)));
  const [dx, dy, dz] = grid.spacing.map(metres);
  const cells = `${grid.dimensions.join(' × ')} voxels`;
  if (!Array.isArray(grid.levels)) return `${cells} of ${dx} × ${dy} × ${dz} m`;
  return `${cells} of ${dx} × ${dy} m, ${grid.dimensions[2]} uneven layers up to ${metres(gridHeight(grid))} m`;
}

/** The scalar to show: the address's, else the first (with a warning for one that is not there). */
function chooseVariable(dataset, wanted, base) {
  const scalars = Object.keys(dataset.variables).filter(
    (name) => dataset.variables[name].kind === 'scalar',
  );
  if (scalars.length === 0)
    throw new Error(`${base}dataset.json has no scalar variable to draw as a volume`);
  const variable = scalars.includes(wanted) ? wanted : scalars[0];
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

async function main() {
  const { state, problems } = queryToState(location.search);
  for (const problem of problems) banner(problem, 'warning');
  const { base, dataset } = await openPageDataset(state.dataset, {
    banner: byId('banner'),
    ranges: state.ranges,
    loading: (folder) => status(`Loading ${new URL('dataset.json', folder)}…`),
  });
  const { scalars, variable } = chooseVariable(dataset, state.variable, base);
  const chosen = chooseSecond(scalars, variable, state.second);
  // the second variable is drawn where the view style blends one in
  const second = blendsSecond(state.style) ? chosen : null;
  const entry = dataset.variables[variable];
  byId('dataset-name').textContent = dataset.name ?? base.href;
  document.title = `Canyon: ${dataset.name ?? 'dataset'}`;
  const { x3dElement, width, height, style, volume } = await openScene(dataset, base, {
    variable,
    second,
    style: state.style,
    iso: state.iso,
    camera: state.camera,
    hidden: state.hidden,
  });

  // what the address holds, kept as the panels change it
  const current = { ...state, variable, second: chosen };
  let shareTimer = null;
  const share = () => {
    clearTimeout(shareTimer);
    shareTimer = setTimeout(() => {
      const query = stateToQuery(current);
      history.replaceState(null, '', query ? `?${query}` : location.pathname);
    }, 150);
  };
  const url = (frame) => new URL(frame, base).href;
  // the variable's frames: PNG atlases, or frames of the dataset's Zarr store
  const frameUrls = variableFrames(dataset, variable).map(url);

  const reopen = (changes) => {
    const query = stateToQuery({ ...current, ...changes });
    location.search = query ? `?${query}` : '';
  };
  variablePicker({
    scalars,
    variable,
    variables: dataset.variables,
    // another variable has its own range: reopen on it with its default function and window
    onChoose: (name) =>
      reopen({
        variable: name,
        points: null,
        window: DEFAULT_STATE.window,
        ...(name === second ? { second: null } : {}),
      }),
  });
  const drawing = stylePanel({
    style: state.style,
    iso: state.iso,
    variable: entry,
    second: chosen,
    onChoose: ({ style, iso }) => reopen({ style, iso }),
  });
  if (drawing.warning) banner(drawing.warning, 'warning');
  secondPicker({
    scalars,
    variable,
    second: chosen,
    variables: dataset.variables,
    onChoose: (name) =>
      reopen({ second: name, secondPoints: null, secondWindow: DEFAULT_STATE.window }),
  });
  // a variable opened without a function in the address takes the one it was last shown with
  const saved = state.points ? null : savedFunction(base.href, variable);
  const editor = transferPanel({
    style,
    name: variable,
    variable: entry,
    state: saved ? { ...state, points: saved.points, window: saved.window ?? state.window } : state,
    onChange: (points, window) => {
      Object.assign(current, { points, window });
      saveFunction(base.href, variable, points, window);
      share();
    },
  });
  const editorB = second
    ? secondPanel({
        dataset,
        base: base.href,
        first: variable,
        name: second,
        frameUrls: variableFrames(dataset, second).map(url),
        state,
        onChange: (points, window) => {
          Object.assign(current, { secondPoints: points, secondWindow: window });
          share();
        },
      })
    : null;
  appearancePanel({
    styles: [style, ...(second ? [byId('style-b')._x3domNode] : [])],
    state,
    onChange: (name, value, changed) => {
      current[name] = value;
      if (changed) share();
    },
  });
  const wind = byId('wind');
  // (made once the time exists; the time's changes reach it from then on)
  let plots = null;
  let section = null;
  let sectionFrame = -1;
  const { time, frames } = timePanel({
    frameUrls,
    atlas: dataset.atlas,
    times: dataset.times ?? frameUrls.map((_, n) => n),
    startTime: dataset.startTime ?? null,
    position: state.time,
    volume,
    wind: wind?._x3domNode ?? null,
    editor,
    onChange: (position, playing) => {
      current.time = position;
      plots?.frameChanged();
      if (section && Math.floor(position) !== sectionFrame) {
        sectionFrame = Math.floor(position);
        section.update();
      }
      if (!playing) share();
    },
  });
  const windVariable = Object.values(dataset.variables).find((v) => v.kind === 'vector');
  windPanel({
    wind,
    variable: windVariable,
    frameUrls: windVariable?.frames?.map(url) ?? [],
    frame: Math.floor(time.position),
    seeding: state.seeding,
    onChange: (seeding) => {
      current.seeding = seeding;
      share();
    },
  });
  layersPanel({
    layers: {
      temperature: byId('volume'),
      buildings: byId('buildings'),
      'buildings-b': byId('buildings-b'),
      wind,
    },
    hidden: state.hidden,
    coverMissing: Boolean(dataset.buildingsCoverMissing),
    onChange: (hidden) => {
      current.hidden = hidden;
      share();
    },
  });
  const navigation = cameraPanel({
    x3dElement,
    dataset,
    aspect: width / height,
    onChange: (camera) => {
      current.camera = camera;
      share();
    },
  });
  current.camera = state.camera;
  plots = plotsPanel({ dataset, variable, frameUrls, time });
  const probe = probePanel({
    x3dElement,
    dataset,
    variable,
    frameUrls,
    time,
    editor,
    opacity: () => current.opacity,
    onProbe: (result) => {
      // the section map rings the probed cell (made below, before any click can come)
      sectionMap.probe(result);
      return plots.show(result);
    },
  });

  const sectionMap = sectionMapPanel({ dataset, variable });
  section = sectionPanel({
    x3dElement,
    dataset,
    variable,
    frameUrls,
    time,
    height: state.section,
    vertical: state.vsection,
    onChange: ({ height, vertical }) => {
      current.section = height;
      current.vsection = vertical;
      share();
    },
    onDraw: (sections) => sectionMap.draw(sections),
  });
  sectionFrame = Math.floor(time.position);
  section.update();
  const figure = exportPanel({
    x3dElement,
    volume,
    title: () =>
      `${dataset.name ?? 'Canyon'}: ${variable}${entry.units ? ` (${entry.units})` : ''}${second ? ` with ${second}` : ''}`,
    subtitle: () => byId('time-label').textContent,
  });
  const movie = recordPanel({
    x3dElement,
    volume,
    wind,
    frames: frameUrls.length,
    show: (position) => time.seek(position),
    navigation,
    name: () => `${dataset.name ?? 'Canyon'}-${variable}${second ? `-${second}` : ''}`,
  });
  const detail = detailPanel({ volume });
  const count = frameUrls.length;
  status(`${gridSummary(dataset.grid)}, ${count} frame${count === 1 ? '' : 's'}`);
  window.canyonViewer = {
    dataset,
    editor,
    editorB,
    time,
    navigation,
    style,
    volume,
    frames,
    probe,
    plots,
    figure,
    movie,
    section,
    sectionMap,
    detail,
    state: current,
  };
}

main().catch((error) => {
  banner(error.message);
  status('');
});
