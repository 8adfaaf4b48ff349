// The appearance panel: global opacity and light factor, as jQuery UI sliders.
import $ from '../jqueryUi.js';

const byId = (id) => document.getElementById(id);

/** Wires the sliders to the styles (every variable shown); onChange(name, value) for the address. */
export function appearancePanel({ styles, state, onChange }) {
  const sliders = [
    ['opacity', 0, 1, 0.005, (value) => styles.forEach((style) => style.setOpacityFactor(value))],
    ['light', 0, 3, 0.05, (value) => styles.forEach((style) => style.setLightFactor(value))],
  ];
  for (const [name, min, max, step, apply] of sliders) {
    const output = byId(`${name}-value`);
    const set = (value, share) => {
      apply(value);
      output.textContent = value.toFixed(name === 'opacity' ? 3 : 2);
      onChange(name, value, share);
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
}
