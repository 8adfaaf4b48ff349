// Each variable keeps its own transfer function in the browser (localStorage), so that switching
// from temperature to NO₂ and back finds each as it was left: stored by dataset and variable as
// the 18 points and the window, the same preset format "Save preset" writes.
import { parsePreset, presetJson } from '../shared/transferPoints.js';

const key = (dataset, variable) => `canyon:transfer-function:${dataset}:${variable}`;

/** The function last used for a variable of a dataset, or null (none, or unreadable). */
export function savedFunction(dataset, variable, storage = globalThis.localStorage) {
  try {
    const text = storage?.getItem(key(dataset, variable));
    return text ? parsePreset(JSON.parse(text), 'saved transfer function') : null;
  } catch {
    return null;
  }
}

/** Keeps a variable's function for next time (silently not, where storage is refused). */
export function saveFunction(dataset, variable, points, window, storage = globalThis.localStorage) {
  try {
    storage?.setItem(key(dataset, variable), JSON.stringify(presetJson(points, window)));
  } catch {
    // private browsing or a full store: the function is simply not remembered
  }
}
