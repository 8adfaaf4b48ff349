// The second variable: a scalar drawn over the first in the same volume (NO₂ over the
// temperature, the wind speed over it), by the scene's BlendedVolumeStyle, sample by sample so
// that both stay depth-correct among the buildings. It has its own picker ("with", #variable-b
// in the layers' fieldset of index.html), transfer function editor (its fieldset, made here),
// window, legend (#legend-b-box, in the view's #legend-box) and remembered function, and
// follows the time as the first does (its frames at the same index and blend). The address:
// `with`, `tf2` and `window2`.
import { transferEditor } from './transferPanel.js';
import { legendName } from '../legend.js';
import { DEFAULT_WINDOW, overlayPoints, PLUME } from '../../shared/transferPoints.js';
import { firstFunction } from '../firstFunction.js';
import { variableFrames } from '../../shared/dataset/frames.js';
import { saveFunction, savedFunction } from '../savedFunctions.js';
import { encodePoints, nameKey, pointsParam, windowParam, windowText } from '../addressKeys.js';

const byId = (id) => document.getElementById(id);
const IDS = { editor: 'tf-b', legend: 'legend-b', ticks: 'legend-b-ticks' };
const MARKUP = `<fieldset id="tf-b-box" hidden>
  <legend>Transfer function of <span id="tf-b-name"></span></legend>
  <div id="tf-b"></div>
</fieldset>`;

export const secondPanel = {
  name: 'second',
  keys: [
    nameKey('with', 'second'),
    {
      name: 'tf2',
      defaults: { secondPoints: null },
      parse(query, state, problems) {
        state.secondPoints = pointsParam(query, 'tf2', problems);
      },
      format: ({ second, secondPoints }) =>
        second && secondPoints ? [['tf2', encodePoints(secondPoints)]] : [],
    },
    {
      name: 'window2',
      defaults: { secondWindow: DEFAULT_WINDOW },
      parse(query, state, problems) {
        state.secondWindow = windowParam(query, 'window2', problems) ?? state.secondWindow;
      },
      format: ({ second, secondWindow }) =>
        second && secondWindow?.join() !== DEFAULT_WINDOW.join()
          ? [['window2', windowText(secondWindow)]]
          : [],
    },
  ],
  /** @returns {Promise<import('../transferEditor.js').TransferEditor | null>} the second's editor, if one is drawn */
  async mount(context) {
    const { dataset, scalars, variable, current, sidebar, reopen } = context;
    picker({
      scalars,
      variable,
      second: current.second,
      variables: dataset.variables,
      onChoose: (name) =>
        reopen({ second: name, secondPoints: null, secondWindow: DEFAULT_WINDOW }),
    });
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    return context.second ? secondEditor(context) : null;
  },
};

/**
 * The picker of the second variable: none, or any scalar but the first; choosing calls
 * onChoose(name | null) (the viewer reopens with it).
 */
function picker({ scalars, variable, second, variables, onChoose }) {
  const select = byId('variable-b');
  const others = scalars.filter((name) => name !== variable);
  select.replaceChildren(
    new Option('nothing', '', false, !second),
    ...others.map((name) => {
      const { units, longName } = variables[name];
      const option = new Option(
        `${name}${units ? ` (${units})` : ''}`,
        name,
        false,
        name === second,
      );
      if (longName) option.title = longName;
      return option;
    }),
  );
  select.disabled = others.length === 0;
  select.addEventListener('change', () => onChoose(select.value || null));
}

/**
 * The second variable's first function where the address gives none: chosen from its first
 * frame as the first variable's is (only its tail drawn, so it does not cover the first), in the
 * overlay's own colours; null (the overlay default) where that frame cannot be read.
 */
async function firstOverlay(dataset, base, second, state) {
  if (state.secondPoints || state.secondWindow.join() !== DEFAULT_WINDOW.join()) return null;
  const urls = variableFrames(dataset, second).map((frame) => new URL(frame, base).href);
  return firstFunction(dataset, dataset.variables[second], urls, {
    frame: state.time,
    palette: PLUME,
  }).catch(() => null);
}

/** The second variable's editor and legend, wired to the scene's `blend` and `style-b` nodes. */
async function secondEditor({ dataset, base, second, state, current, share }) {
  byId('tf-b-box').hidden = false;
  byId('legend-b-box').hidden = false;
  byId('tf-b-name').textContent = second;
  byId('legend-b-name').textContent = legendName('with', second, dataset.variables[second].units);
  byId('blend')._x3domNode.setFrames(
    variableFrames(dataset, second).map((frame) => new URL(frame, base).href),
  );
  const saved = state.secondPoints ? null : savedFunction(base.href, second);
  const shown = saved ?? (await firstOverlay(dataset, base, second, state));
  return transferEditor({
    style: byId('style-b')._x3domNode,
    variable: dataset.variables[second],
    state: {
      points: shown?.points ?? state.secondPoints,
      window: shown?.window ?? state.secondWindow,
    },
    ids: IDS,
    defaults: overlayPoints,
    onChange: (points, window) => {
      saveFunction(base.href, second, points, window);
      Object.assign(current, { secondPoints: points, secondWindow: window });
      share();
    },
  });
}
