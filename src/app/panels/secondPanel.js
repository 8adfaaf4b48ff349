// The second variable: a scalar drawn over the first in the same volume (NO₂ over the
// temperature, the wind speed over it), by the scene's BlendedVolumeStyle, sample by sample so
// that both stay depth-correct among the buildings. It has its own picker ("with"), transfer
// function editor, window, legend and remembered function, and follows the time as the first
// does (its frames at the same index and blend).
import { transferPanel } from './transferPanel.js';
import { overlayPoints } from '../../shared/transferPoints.js';
import { saveFunction, savedFunction } from '../savedFunctions.js';

const byId = (id) => document.getElementById(id);
const IDS = { editor: 'tf-b', legend: 'legend-b', ticks: 'legend-b-ticks', presets: false };

/**
 * The picker of the second variable: none, or any scalar but the first; choosing calls
 * onChoose(name | null) (the viewer reopens with it).
 */
export function secondPicker({ scalars, variable, second, variables, onChoose }) {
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
 * The second variable's editor and legend, wired to the scene's `blend` and `style-b` nodes.
 * @param {object} options dataset, base (the dataset's URL, for the remembered function), first
 *   and name (the two variables), frameUrls (the second's frames), state (the address's
 *   secondPoints and secondWindow), onChange(points, window)
 * @returns {import('../transferEditor.js').TransferEditor}
 */
export function secondPanel({ dataset, base, first, name, frameUrls, state, onChange }) {
  const entry = dataset.variables[name];
  const label = (variable) => {
    const units = dataset.variables[variable].units;
    return `${variable}${units ? ` (${units})` : ''}`;
  };
  byId('tf-b-box').hidden = false;
  byId('legend-b-box').hidden = false;
  byId('tf-b-name').textContent = name;
  // two legends: each says whose it is
  byId('legend-name').hidden = false;
  byId('legend-name').textContent = label(first);
  byId('legend-b-name').textContent = label(name);
  byId('blend')._x3domNode.setFrames(frameUrls);
  const saved = state.secondPoints ? null : savedFunction(base, name);
  return transferPanel({
    style: byId('style-b')._x3domNode,
    name,
    variable: entry,
    state: {
      points: saved?.points ?? state.secondPoints,
      window: saved?.window ?? state.secondWindow,
    },
    ids: IDS,
    defaults: overlayPoints,
    onChange: (points, window) => {
      saveFunction(base, name, points, window);
      onChange(points, window);
    },
  });
}
