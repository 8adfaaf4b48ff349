// The transfer-function panel (its fieldset, made here): the 18-point editor with its window over
// the histogram of the frame shown, the colour legend in the variable's units (#legend, in the
// view's #legend-box of index.html), and presets loaded and saved. A variable opened without a
// function in the address takes the one it was last shown with (savedFunctions.js). The
// address: `tf` (the 18 points as hex RGBA) and `window`.
import { drawLegend, legendName } from '../legend.js';
import {
  DEFAULT_WINDOW,
  defaultPoints,
  parsePreset,
  presetJson,
} from '../../shared/transferPoints.js';
import { firstFunction } from '../firstFunction.js';
import { saveFunction, savedFunction } from '../savedFunctions.js';
import { encodePoints, pointsParam, windowParam, windowText } from '../addressKeys.js';
import { banner, status } from './banner.js';

const byId = (id) => document.getElementById(id);

const MARKUP = `<fieldset>
  <legend>Transfer function</legend>
  <div id="tf"></div>
  <div class="row">
    <label class="button">Load preset…<input type="file" id="preset-file" accept=".json,application/json" hidden /></label>
    <button id="preset-save">Save preset</button>
  </div>
</fieldset>`;

// the first variable's editor and legend; a second variable's have their own (secondPanel.js)
const FIRST = { editor: 'tf', legend: 'legend', ticks: 'legend-ticks' };

/** The address: `tf` (the 18 points as hex RGBA, null: the defaults) and `window` (codes). */
const TRANSFER_KEYS = [
  {
    name: 'tf',
    defaults: { points: null },
    parse(query, state, problems) {
      state.points = pointsParam(query, 'tf', problems);
    },
    format: ({ points }) => (points ? [['tf', encodePoints(points)]] : []),
  },
  {
    name: 'window',
    defaults: { window: DEFAULT_WINDOW },
    parse(query, state, problems) {
      state.window = windowParam(query, 'window', problems) ?? state.window;
    },
    format: ({ window }) =>
      window && window.join() !== DEFAULT_WINDOW.join() ? [['window', windowText(window)]] : [],
  },
];

export const transferPanel = {
  name: 'transfer',
  keys: TRANSFER_KEYS,
  /** @returns {Promise<import('../transferEditor.js').TransferEditor>} */
  async mount(context) {
    const { base, dataset, variable, entry, frameUrls, scene, sidebar, state } = context;
    const { current, share, panels, on } = context;
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    const saved = state.points ? null : savedFunction(base.href, variable);
    const shown = saved
      ? { ...state, points: saved.points, window: saved.window ?? state.window }
      : await chosenFunction(state, dataset, entry, frameUrls);
    // the function taken from the browser's memory goes into the address too, or a colleague
    // given the link sees the default function
    if (saved) {
      Object.assign(current, { points: shown.points, window: shown.window });
      share();
    }
    const editor = await transferEditor({
      style: scene.style,
      variable: entry,
      state: shown,
      onChange: (points, window) => {
        Object.assign(current, { points, window });
        saveFunction(base.href, variable, points, window);
        share();
      },
    });
    byId('legend-name').textContent = legendName('volume', variable, entry.units);
    wirePresets(editor, variable);
    showHistograms(editor, panels, on);
    return editor;
  },
};

/**
 * The function of a variable the address gives none of (nor the browser's memory): chosen from
 * the values of the frame it opens on (autoTransfer.js), the same for everyone who opens the
 * address; the fixed default where that frame cannot be read.
 */
async function chosenFunction(state, dataset, entry, urls) {
  if (state.points || state.window.join() !== DEFAULT_WINDOW.join()) return state;
  try {
    const chosen = await firstFunction(dataset, entry, urls, { frame: state.time });
    return chosen ? { ...state, ...chosen } : state;
  } catch {
    // the frame's failure is said by the frames' banner; the default function meanwhile
    return state;
  }
}

/**
 * A transfer function's editor on a style node, with its legend.
 * @param {object} options style (the OpacityMapVolumeStyle node), variable (its description),
 *   state (points, window), onChange(points, window), ids (of the editor, the legend and its
 *   ticks; default the first variable's), defaults (the points before any are given)
 * @returns {Promise<import('../transferEditor.js').TransferEditor>}
 */
export async function transferEditor({
  style,
  variable,
  state,
  onChange,
  ids = FIRST,
  defaults = defaultPoints,
}) {
  const { TransferEditor } = await import('../transferEditor.js');
  const legend = () =>
    drawLegend(
      byId(ids.legend),
      byId(ids.ticks),
      editor.table,
      editor.window,
      variable.range,
      variable.units,
    );
  const editor = new TransferEditor(byId(ids.editor), {
    points: state.points ?? defaults(),
    window: state.window,
    range: variable.range,
    units: variable.units,
    onChange: () => {
      style.setTransferFunction(editor.table);
      legend();
      onChange(editor.points, editor.window);
    },
  });
  style.setTransferFunction(editor.table);
  legend();
  return editor;
}

/** The histogram of the frame shown behind the editor, following the time. */
function showHistograms(editor, { time, frames }, on) {
  let shown = -1;
  const show = (position) => {
    const index = Math.floor(position);
    if (index === shown) return;
    shown = index;
    frames.histogram(index).then(
      (counts) => editor.setHistogram(counts),
      (error) => {
        editor.setHistogram(null);
        // a frame that loaded but does not fit the atlas is said; one that failed is already
        if (/pixels, but dataset\.json/.test(error.message))
          banner(error.message, 'error', 'frame-size');
      },
    );
  };
  show(time.position);
  on('frame', ({ position }) => show(position));
}

function wirePresets(editor, name) {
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
    link.download = `${name}-transfer-function.json`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  });
}
