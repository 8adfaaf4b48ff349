// The viewer's shareable state in the page address, so that a link reopens the same view. The
// page's own keys are here (which dataset, and the value ranges of a store's variables); every
// other key is a panel's (src/app/panels/index.js says what a key is), and this module puts
// them together: the defaults of all, read from a query string, written to one. Defaults are
// left out of the address; a damaged key falls back to its default with a line in `problems`.
// Pure: no DOM (the panel modules' tops import none, so this runs in Node too).
import { PANELS } from './panels/index.js';

export { encodePoints, decodePoints } from './addressKeys.js';
export { SEEDING_LIMITS } from './panels/windPanel.js';

const DEFAULT_DATASET = 'datasets/sample/';

/** The page's keys: the dataset folder, and the ranges of a Zarr store's variables. */
const PAGE_KEYS = [
  {
    name: 'dataset',
    defaults: { dataset: DEFAULT_DATASET },
    parse(query, state) {
      if (query.get('dataset')) state.dataset = query.get('dataset').replace(/\/?$/, '/');
    },
    format: ({ dataset }) => (dataset && dataset !== DEFAULT_DATASET ? [['dataset', dataset]] : []),
  },
  {
    // { NAME: [low, high] } (range=NAME:LO:HI, repeated)
    name: 'range',
    defaults: { ranges: {} },
    parse(query, state, problems) {
      state.ranges = {};
      for (const text of query.getAll('range')) {
        const [name, low, high] = text.split(':');
        if (name && Number(low) < Number(high)) state.ranges[name] = [Number(low), Number(high)];
        else
          problems.push(
            `range=${text} is not NAME:LOW:HIGH with LOW < HIGH; the first frame's is used`,
          );
      }
    },
    format: ({ ranges }) =>
      Object.entries(ranges ?? {}).map(([name, [low, high]]) => [
        'range',
        `${name}:${low}:${high}`,
      ]),
  },
];

/**
 * The order the address has always been written in, kept so that a link is written as it was
 * before the panels had keys of their own (and read in it: problems are said in this order); a
 * key not named here follows them, in the panels' order. Nothing needs adding here.
 */
const ADDRESS_ORDER = [
  'dataset',
  'variable',
  't',
  'tf',
  'window',
  'style',
  'iso',
  'range',
  'with',
  'tf2',
  'window2',
  'opacity',
  'light',
  'camera',
  'hide',
  'seeds',
  'section',
  'vsection',
];

/** Every key of the address: the page's and those of `panels` (default: every panel's). */
export function addressKeys(panels = PANELS) {
  const place = ({ name }) => {
    const at = ADDRESS_ORDER.indexOf(name);
    return at < 0 ? ADDRESS_ORDER.length : at;
  };
  return [...PAGE_KEYS, ...panels.flatMap((panel) => panel.keys ?? [])].sort(
    (a, b) => place(a) - place(b),
  );
}

/** The state with every key at its default. */
function defaults(keys) {
  return Object.assign({}, ...keys.map((key) => key.defaults));
}

/** The state of an address with nothing in it (the panels' keys as they are listed at load). */
export const DEFAULT_STATE = Object.freeze(defaults(addressKeys()));

/** The query string (without '?') of a state; defaults are omitted. */
export function stateToQuery(state, keys = addressKeys()) {
  const query = new URLSearchParams();
  for (const key of keys) for (const [name, value] of key.format(state)) query.append(name, value);
  return query.toString();
}

/**
 * The state in a query string, over the defaults. Values that do not parse are reported in
 * `problems` (one readable line each) and left at their defaults, so a damaged link still opens.
 */
export function queryToState(search, keys = addressKeys()) {
  const query = new URLSearchParams(search);
  const state = defaults(keys);
  const problems = [];
  for (const key of keys) key.parse(query, state, problems);
  return { state, problems };
}
