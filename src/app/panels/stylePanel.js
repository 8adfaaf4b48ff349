// How the volume is drawn: translucent, shaded, its maximum along the ray, or an isosurface at a
// value in the variable's units (src/shared/viewStyles.js). A change reopens the view, which
// the address then holds.
import { VIEW_STYLES, blendsSecond } from '../../shared/viewStyles.js';

const byId = (id) => document.getElementById(id);

/**
 * @param {object} options style and iso (the address's), variable (the drawn one's description),
 *   second (the second variable's name, or null), onChoose({ style, iso })
 * @returns {{ warning: string | null }} what cannot be drawn as asked
 */
export function stylePanel({ style, iso, variable, second, onChoose }) {
  const select = byId('render-style');
  select.replaceChildren(
    ...Object.entries(VIEW_STYLES).map(
      ([key, label]) => new Option(label, key, false, key === style),
    ),
  );
  const input = byId('iso-value');
  const [low, high] = variable.range;
  input.min = String(low);
  input.max = String(high);
  input.step = 'any';
  input.value = String(Number((iso ?? (low + high) / 2).toPrecision(6)));
  byId('iso-units').textContent = variable.units ?? '';
  byId('iso-row').hidden = style !== 'iso';
  const choose = () =>
    onChoose({
      style: select.value,
      iso: select.value === 'iso' ? Number(input.value) : null,
    });
  select.addEventListener('change', choose);
  input.addEventListener('change', choose);
  return {
    warning:
      second && !blendsSecond(style)
        ? `the ${VIEW_STYLES[style]} view draws one variable; ${second} is not shown`
        : null,
  };
}
