// The convert command --inspect suggests for a file: the model's usual fields on its main grid
// (θ, temperature, the wind, humidity, TKE, pressure: src/shared/usualFields.js) and nothing
// else, the wind as --wind, and the buildings of a PALM run's static driver beside it. A scientist
// adds any other variable the report lists; a suggestion of 23 WRF variables, cloud fraction
// first, would have them remove twenty.
import {
  isAvoided,
  rankVariables,
  usualField,
  usualVariables,
} from '../../src/shared/usualFields.js';
import { shellWord } from './shellWord.js';

const WIND = ['eastward wind', 'northward wind', 'upward wind'];

/**
 * The command for a file's variables on its main grid (see the top).
 * @param {string} file the file as the user named it
 * @param {{ name: string, longName?: string|null, units?: string|null }[]} variables those on the
 *   main grid, in the file's order
 * @param {{ model?: string|null, buildings?: string|null }} [options] buildings: a --buildings FILE
 * @returns {{ command: string, chosen: string[], others: string[] }} the command line, the
 *   variables it names, and the others on the grid that are no category, mask or coordinate
 */
export function suggestedCommand(file, variables, { model = null, buildings = null } = {}) {
  // (no prototype: a variable may be called "__proto__")
  const hints = { longNames: Object.create(null), units: Object.create(null), model };
  for (const { name, longName, units } of variables) {
    hints.longNames[name] = longName ?? null;
    hints.units[name] = units ?? null;
  }
  const names = variables.map((variable) => variable.name);
  let chosen = usualVariables(names, hints);
  // no usual field at all (a pollutant-only file, an unknown convention): its best variable
  if (chosen.length === 0) chosen = rankVariables(names, hints).slice(0, 1);
  const words = ['npm run convert -- --out OUT'];
  for (const name of chosen)
    words.push(`--var ${shellWord(`${datasetName(name)}=${file}:${name}`)}`);
  const fieldOf = (name) =>
    usualField(name, { longName: hints.longNames[name], units: hints.units[name], model });
  const wind = WIND.map((field) => chosen.find((name) => fieldOf(name) === field));
  if (wind[0] && wind[1]) words.push(`--wind ${wind.filter(Boolean).map(datasetName).join(',')}`);
  if (buildings) words.push(`--buildings ${shellWord(buildings)}`);
  const others = names.filter(
    (name) => !chosen.includes(name) && !isAvoided(name, hints.longNames[name]),
  );
  return { command: words.join(' '), chosen, others };
}

/**
 * A dataset variable name for a file's variable (the contract allows letters, digits, _ and -):
 * ENVI-met's "Flow u" becomes Flow_u.
 */
export function datasetName(name) {
  const safe = String(name)
    .replace(/[^\w-]+/g, '_')
    .replace(/^_+|_+$/g, '');
  const named = /^[A-Za-z_]/.test(safe) ? safe : `_${safe}`;
  return named in Object.prototype ? `${named}_` : named;
}
