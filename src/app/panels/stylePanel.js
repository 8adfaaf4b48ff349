// How the volume is drawn (#render-style and #iso-row, in the layers' fieldset of index.html):
// translucent, shaded, its maximum along the ray, or an isosurface at a value in the variable's
// units (src/shared/viewStyles.js). A change reopens the view, which the address then holds:
// `style` and `iso`.
import { VIEW_STYLES, blendsSecond } from '../../shared/viewStyles.js';
import { numberParam } from '../addressKeys.js';
import { banner } from './banner.js';

const byId = (id) => document.getElementById(id);
const DEFAULT_STYLE = 'opacity';

/** The address: `style` (a key of VIEW_STYLES) and `iso` (the isosurface's value in units). */
const STYLE_KEYS = [
  {
    name: 'style',
    defaults: { style: DEFAULT_STYLE },
    parse: parseStyle,
    format: ({ style }) => (style && style !== DEFAULT_STYLE ? [['style', style]] : []),
  },
  {
    name: 'iso',
    defaults: { iso: null },
    parse(query, state, problems) {
      state.iso = numberParam(query, 'iso', () => true, problems) ?? state.iso;
    },
    format: ({ style, iso }) =>
      style === 'iso' && Number.isFinite(iso) ? [['iso', String(iso)]] : [],
  },
];

export const stylePanel = {
  name: 'style',
  keys: STYLE_KEYS,
  mount({ state, entry, current, reopen }) {
    const select = byId('render-style');
    select.replaceChildren(
      ...Object.entries(VIEW_STYLES).map(
        ([key, label]) => new Option(label, key, false, key === state.style),
      ),
    );
    const input = byId('iso-value');
    const [low, high] = entry.range;
    input.min = String(low);
    input.max = String(high);
    input.step = 'any';
    input.value = String(Number((state.iso ?? (low + high) / 2).toPrecision(6)));
    byId('iso-units').textContent = entry.units ?? '';
    byId('iso-row').hidden = state.style !== 'iso';
    const choose = () =>
      reopen({
        style: select.value,
        iso: select.value === 'iso' ? Number(input.value) : null,
      });
    select.addEventListener('change', choose);
    input.addEventListener('change', choose);
    // the second variable of the address, where this style cannot draw it
    if (current.second && !blendsSecond(state.style))
      banner(
        `the ${VIEW_STYLES[state.style]} view draws one variable; ${current.second} is not shown`,
        'warning',
      );
    return null;
  },
};

function parseStyle(query, state, problems) {
  if (!query.has('style')) return;
  if (query.get('style') in VIEW_STYLES) state.style = query.get('style');
  else
    problems.push(
      `style=${query.get('style')} is not one of ${Object.keys(VIEW_STYLES).join(', ')}; drawing it translucent`,
    );
}
