// The appearance panel (its fieldset, made here): global opacity and light factor, as jQuery UI
// sliders, on every variable's style. The address: `opacity` and `light`.
import { numberParam, round } from '../addressKeys.js';

const byId = (id) => document.getElementById(id);
const MARKUP = `<fieldset>
  <legend>Appearance</legend>
  <div class="slider-row">
    <span>Opacity</span>
    <div id="opacity-slider"></div>
    <output id="opacity-value"></output>
  </div>
  <div class="slider-row">
    <span>Light</span>
    <div id="light-slider"></div>
    <output id="light-value"></output>
  </div>
</fieldset>`;

/** A factor of the address (0 to 10), written to 3 decimals where it is not `fallback`. */
const factorKey = (name, fallback) => ({
  name,
  defaults: { [name]: fallback },
  parse(query, state, problems) {
    state[name] = numberParam(query, name, (v) => v >= 0 && v <= 10, problems) ?? state[name];
  },
  format: (state) => (state[name] !== fallback ? [[name, String(round(state[name], 3))]] : []),
});

export const appearancePanel = {
  name: 'appearance',
  keys: [factorKey('opacity', 0.3), factorKey('light', 1)],
  async mount({ second, scene, sidebar, state, current, share }) {
    const [{ default: $ }] = await Promise.all([
      import('../jqueryUi.js'),
      import('./appearancePanel.css'),
    ]);
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    const styles = [scene.style, ...(second ? [byId('style-b')._x3domNode] : [])];
    const sliders = [
      ['opacity', 0, 1, 0.005, (value) => styles.forEach((style) => style.setOpacityFactor(value))],
      ['light', 0, 3, 0.05, (value) => styles.forEach((style) => style.setLightFactor(value))],
    ];
    for (const [name, min, max, step, apply] of sliders) {
      const output = byId(`${name}-value`);
      const set = (value, changed) => {
        apply(value);
        output.textContent = value.toFixed(name === 'opacity' ? 3 : 2);
        current[name] = value;
        if (changed) share();
      };
      $(byId(`${name}-slider`)).slider({
        min,
        max,
        step,
        value: state[name],
        slide: (_, ui) => set(ui.value, true),
        change: (event, ui) => event.originalEvent && set(ui.value, true),
      });
      set(state[name], false);
    }
    return null;
  },
};
