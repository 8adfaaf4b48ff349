// The viewer page: opens a dataset folder (?dataset=URL, default the sample), draws its
// temperature as a volume with its buildings, and gives the seed paper's controls (18-point
// transfer function with window level, global opacity, light factor, time with playback,
// navigation buttons) plus layers, a colour legend in physical units, the histogram behind the
// editor, presets, and an address that reopens the same view.
import $ from './jqueryUi.js';
import { TransferEditor } from './transferEditor.js';
import { TimeControls } from './timeControls.js';
import { Navigation } from './navigation.js';
import { Frames } from './frames.js';
import { drawLegend } from './legend.js';
import { viridis } from '../shared/colorMap.js';
import { queryToState, stateToQuery } from './urlState.js';
import { datasetSceneMarkup, gridSize } from '../shared/sceneMarkup.js';
import { gridHeight } from '../shared/levels.js';
import { overviewViewpoint, geographicToWorld } from '../shared/viewpoint.js';
import { defaultPoints, parsePreset, presetJson } from '../shared/transferPoints.js';
import { allowedOrigins, confirmInBanner, loadDataset } from './datasetLoader.js';

const byId = (id) => document.getElementById(id);

/**
 * A message in the page's banner (and the console); errors stay until the page reloads. A message
 * with a `key` replaces the earlier one of that key, so a growing count stays one line.
 */
function banner(message, kind = 'error', key = null) {
  const box = byId('banner');
  let line = key ? box.querySelector(`:scope > [data-key="${key}"]`) : null;
  if (!line) {
    line = document.createElement('div');
    if (key) line.dataset.key = key;
    box.appendChild(line);
    (kind === 'error' ? console.error : console.warn)(`Canyon: ${message}`);
  }
  line.className = kind;
  line.textContent = message;
  box.hidden = false;
}

function status(text) {
  byId('status').textContent = text;
}

/** "250 × 250 × 25 voxels of 4 × 4 × 4 m", or with uneven layers "… of 1 × 1 m, 30 layers up to 985 m". */
function gridSummary(grid) {
  const metres = (value) => String(Number(value.toPrecision(4)));
  const [dx, dy, dz] = grid.spacing.map(metres);
  const cells = `${grid.dimensions.join(' × ')} voxels`;
  if (!Array.isArray(grid.levels)) return `${cells} of ${dx} × ${dy} × ${dz} m`;
  return `${cells} of ${dx} × ${dy} m, ${grid.dimensions[2]} uneven layers up to ${metres(gridHeight(grid))} m`;
}

/** Says in the banner when the buildings cannot be had (x3dom's Inline would stay silent). */
async function checkBuildings(url) {
  let problem = null;
  try {
    const response = await fetch(url);
    const type = response.headers.get('content-type') ?? '';
    if (!response.ok) problem = `HTTP ${response.status}`;
    else if (/^text\/html\b/i.test(type)) problem = 'the server answered with a web page';
    else if (!/<X3D\b/i.test((await response.text()).slice(0, 4096))) problem = 'not an X3D file';
  } catch (error) {
    problem = error.message;
  }
  if (problem)
    banner(`Cannot load the buildings ${url} (${problem}); the volume is shown without them.`);
}

/** Resolves once x3dom has made the nodes of the scene and its runtime. */
function whenReady(x3dElement) {
  return new Promise((resolve) => {
    const poll = () => {
      const style = byId('style')?._x3domNode;
      const volume = byId('volume')?._x3domNode;
      const wind = byId('wind');
      if (
        style &&
        volume &&
        (!wind || wind._x3domNode) &&
        x3dElement.runtime?.canvas?.doc?._viewarea
      )
        resolve({ style, volume });
      else requestAnimationFrame(poll);
    };
    poll();
  });
}

async function main() {
  const { state, problems } = queryToState(location.search);
  for (const problem of problems) banner(problem, 'warning');
  const base = new URL(state.dataset, location.href);
  status(`Loading ${new URL('dataset.json', base)}…`);
  const dataset = await loadDataset(base, {
    pageOrigin: location.origin,
    allowed: allowedOrigins(document),
    confirm: (origin) => confirmInBanner(byId('banner'), origin),
  });
  const scalars = Object.keys(dataset.variables).filter(
    (name) => dataset.variables[name].kind === 'scalar',
  );
  if (scalars.length === 0)
    throw new Error(`${base}dataset.json has no scalar variable to draw as a volume`);
  const variable = scalars.includes(state.variable) ? state.variable : scalars[0];
  if (state.variable && state.variable !== variable)
    banner(
      `the dataset has no scalar variable "${state.variable}"; showing ${variable}`,
      'warning',
    );
  const entry = dataset.variables[variable];
  if (dataset.buildings) checkBuildings(new URL(dataset.buildings, base));
  byId('dataset-name').textContent = dataset.name ?? base.href;
  document.title = `Canyon: ${dataset.name ?? 'dataset'}`;

  // the scene
  const view = byId('view');
  const width = view.clientWidth;
  const height = view.clientHeight;
  const x3dElement = document.createElement('x3d');
  x3dElement.id = 'scene';
  for (const [name, value] of Object.entries({
    width: '100%',
    height: '100%',
    showStat: 'false',
    showLog: 'false',
    showProgress: 'false',
  }))
    x3dElement.setAttribute(name, value);
  x3dElement.innerHTML = datasetSceneMarkup(dataset, base.href, {
    variable,
    width,
    height,
    background: [0.07, 0.08, 0.09],
    camera: state.camera,
    wind: { render: String(!state.hidden.includes('wind')) },
  });
  view.appendChild(x3dElement);
  if (document.readyState === 'complete') globalThis.x3dom.reload();
  const { style, volume } = await whenReady(x3dElement);

  const frameUrls = entry.frames.map((frame) => new URL(frame, base).href);
  volume.setFrames(frameUrls);
  let firstFailure = null;
  const frames = new Frames(frameUrls, (loaded, total, failure) => {
    if (failure) {
      firstFailure ??= failure;
      const failed = frames.failed.length;
      banner(`${failed} of ${total} frames failed: first ${firstFailure}`, 'error', 'frames');
    }
    byId('frames-progress').textContent =
      loaded < total ? `frames ${loaded}/${total}` : `${total} frames loaded`;
  });
  frames.prefetch();

  // transfer function, opacity, light
  const current = { ...state, variable };
  let shareTimer = null;
  const share = () => {
    clearTimeout(shareTimer);
    shareTimer = setTimeout(() => {
      const query = stateToQuery(current);
      history.replaceState(null, '', query ? `?${query}` : location.pathname);
    }, 150);
  };
  const legend = () =>
    drawLegend(
      byId('legend'),
      byId('legend-ticks'),
      editor.table,
      editor.window,
      entry.range,
      entry.units,
    );
  const editor = new TransferEditor(byId('tf'), {
    points: state.points ?? defaultPoints(),
    window: state.window,
    range: entry.range,
    units: entry.units,
    onChange: () => {
      style.setTransferFunction(editor.table);
      current.points = editor.points;
      current.window = editor.window;
      legend();
      share();
    },
  });
  style.setTransferFunction(editor.table);
  legend();

  const sliders = [
    ['opacity', 0, 1, 0.005, (value) => style.setOpacityFactor(value)],
    ['light', 0, 3, 0.05, (value) => style.setLightFactor(value)],
  ];
  for (const [name, min, max, step, apply] of sliders) {
    const output = byId(`${name}-value`);
    const set = (value) => {
      apply(value);
      current[name] = value;
      output.textContent = value.toFixed(name === 'opacity' ? 3 : 2);
    };
    $(byId(`${name}-slider`)).slider({
      min,
      max,
      step,
      value: state[name],
      slide: (_, ui) => (set(ui.value), share()),
      change: (event, ui) => event.originalEvent && (set(ui.value), share()),
    });
    set(state[name]);
  }

  // presets
  byId('preset-file').addEventListener('change', async (event) => {
    const file = event.target.files[0];
    if (!file) return;
    try {
      const preset = parsePreset(JSON.parse(await file.text()), file.name);
      editor.load(preset.points, preset.window);
      status(`loaded the preset ${file.name}`);
    } catch (error) {
      banner(`${file.name}: ${error.message.replace(`${file.name}: `, '')}`);
    }
    event.target.value = '';
  });
  byId('preset-save').addEventListener('click', () => {
    const blob = new Blob([JSON.stringify(presetJson(editor.points, editor.window), null, 1)], {
      type: 'application/json',
    });
    const link = document.createElement('a');
    link.href = URL.createObjectURL(blob);
    link.download = `${variable}-transfer-function.json`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  });

  // time
  const showHistogram = (index) =>
    frames.histogram(index).then(
      (counts) => editor.setHistogram(counts),
      () => editor.setHistogram(null),
    );
  let histogramFrame = -1;
  const time = new TimeControls(byId('time'), {
    times: dataset.times ?? entry.frames.map((_, n) => n),
    startTime: dataset.startTime ?? null,
    position: state.time,
    onChange: (position) => {
      const index = Math.floor(position);
      volume.setFrame(index, position - index);
      byId('wind')?._x3domNode?.setFrame(index, 0);
      current.time = position;
      if (index !== histogramFrame) showHistogram((histogramFrame = index));
      if (!time.playing) share();
    },
  });
  {
    const index = Math.floor(time.position);
    volume.setFrame(index, time.position - index);
    byId('wind')?._x3domNode?.setFrame(index, 0);
    showHistogram((histogramFrame = index));
  }

  // wind streamlines: integrated in a worker for the frame shown
  const wind = byId('wind');
  const windEntry = Object.values(dataset.variables).find((v) => v.kind === 'vector');
  byId('wind-controls').hidden = !wind;
  if (wind) {
    const windNode = wind._x3domNode;
    windNode.setFrames(windEntry.frames.map((frame) => new URL(frame, base).href));
    windNode.setFrame(Math.floor(time.position), 0);
    const windStyle = byId('windStyle');
    const controls = [
      ['wind-seeding', 'seeding', 'kind'],
      ['wind-height', 'height', 'height'],
      ['wind-count', 'count', 'count'],
      ['wind-separation', 'separation', 'separation'],
    ];
    for (const [id, field, key] of controls) {
      const input = byId(id);
      if (state.seeding) input.value = String(state.seeding[key]);
      windStyle.setAttribute(field, input.value);
      input.addEventListener('change', () => {
        windStyle.setAttribute(field, input.value);
        byId('wind-status').textContent = 'integrating…';
        current.seeding = Object.fromEntries(
          controls.map(([other, , name]) => [
            name,
            name === 'kind' ? byId(other).value : Number(byId(other).value),
          ]),
        );
        share();
      });
    }
    byId('wind-height').disabled = byId('wind-seeding').value !== 'plane';
    byId('wind-seeding').addEventListener('change', () => {
      byId('wind-height').disabled = byId('wind-seeding').value !== 'plane';
    });
    // the line count, time and speed legend each time a frame's lines are in
    const table = new Uint8Array(1024);
    for (let code = 1; code < 256; code++) table.set([...viridis((code - 1) / 254), 255], 4 * code);
    const showLines = (lines) => {
      byId('wind-status').textContent =
        `${lines.lines} lines, integrated in ${lines.seconds.toFixed(2)} s`;
      byId('wind-legend-box').hidden = false;
      drawLegend(
        byId('wind-legend'),
        byId('wind-legend-ticks'),
        table,
        [1, 255],
        lines.range,
        windEntry.units ?? '',
      );
    };
    wind.addEventListener('streamlines', ({ detail }) => showLines(detail));
    if (windNode.streamlines) showLines(windNode.streamlines);
  }

  // layers
  const layers = { temperature: byId('volume'), buildings: byId('buildings'), wind };
  byId('layer-buildings').disabled = !layers.buildings;
  byId('layer-wind').disabled = !wind;
  // buildings made from the mask hide the missing voxels: while they show, the ray caster may
  // skip its per-sample mask
  const maskOcclusion = () =>
    layers.temperature?.setAttribute(
      'missing',
      dataset.buildingsCoverMissing && byId('layer-buildings').checked ? 'occluded' : 'mask',
    );
  for (const [name, element] of Object.entries(layers)) {
    const box = byId(`layer-${name}`);
    box.checked = Boolean(element) && !state.hidden.includes(name);
    if (element) element.setAttribute('render', String(box.checked));
    box.addEventListener('change', () => {
      element?.setAttribute('render', String(box.checked));
      maskOcclusion();
      current.hidden = Object.keys(layers).filter((layer) => !byId(`layer-${layer}`).checked);
      share();
    });
  }
  maskOcclusion();

  // camera
  const size = gridSize(dataset);
  const overview = overviewViewpoint([0, 0, 0], size, width / height);
  const corners = [geographicToWorld([0, 0, 0]), geographicToWorld(size)];
  const navigation = new Navigation(x3dElement, {
    home: {
      eye: overview.position,
      target: overview.centre,
      up: [0, 1, 0],
    },
    box: {
      min: [0, 1, 2].map((a) => Math.min(corners[0][a], corners[1][a])),
      max: [0, 1, 2].map((a) => Math.max(corners[0][a], corners[1][a])),
    },
    onChange: (camera) => {
      current.camera = camera;
      share();
    },
  });
  navigation.wireButtons(byId('navigation'));
  current.camera = state.camera;

  status(
    `${gridSummary(dataset.grid)}, ${entry.frames.length} frame${entry.frames.length === 1 ? '' : 's'}`,
  );
  window.canyonViewer = { editor, time, navigation, style, volume, frames, state: current };
}

main().catch((error) => {
  banner(error.message);
  status('');
});
