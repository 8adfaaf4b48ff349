// The layers panel: the volume (with the variable it shows), the buildings and the wind, each
// shown or hidden; the variable picker over the dataset's scalars.
const byId = (id) => document.getElementById(id);

/**
 * @param {object} options layers ({ temperature, buildings, wind }: elements or null), hidden
 *   (names hidden by the address), coverMissing (dataset.buildingsCoverMissing), onChange(hidden)
 */
export function layersPanel({ layers, hidden, coverMissing, onChange }) {
  byId('layer-buildings').disabled = !layers.buildings;
  // a scenario difference's B buildings: offered only when the dataset has them
  byId('layer-buildings-b').closest('label').hidden = !layers['buildings-b'];
  byId('layer-wind').disabled = !layers.wind;
  // buildings that hide every missing voxel: while they show, the ray caster may skip its
  // per-sample mask
  const maskOcclusion = () =>
    layers.temperature?.setAttribute(
      'missing',
      coverMissing && byId('layer-buildings').checked ? 'occluded' : 'mask',
    );
  for (const [name, element] of Object.entries(layers)) {
    const box = byId(`layer-${name}`);
    // B's buildings (a scenario difference) start hidden: A's are the dataset's
    box.checked = Boolean(element) && name !== 'buildings-b' && !hidden.includes(name);
    if (element) element.setAttribute('render', String(box.checked));
    box.addEventListener('change', () => {
      element?.setAttribute('render', String(box.checked));
      maskOcclusion();
      onChange(
        Object.keys(layers).filter((layer) => layers[layer] && !byId(`layer-${layer}`).checked),
      );
    });
  }
  maskOcclusion();
}

/**
 * The variable picker: the dataset's scalars, the one shown selected; choosing another calls
 * onChoose(name) (the viewer reopens on it, each variable with its own transfer function).
 */
export function variablePicker({ scalars, variable, variables, onChoose }) {
  const select = byId('variable');
  select.replaceChildren(
    ...scalars.map((name) => {
      const { units, longName } = variables[name];
      const label = `${name}${units ? ` (${units})` : ''}`;
      const option = new Option(label, name, false, name === variable);
      if (longName) option.title = longName;
      return option;
    }),
  );
  select.disabled = scalars.length < 2;
  select.addEventListener('change', () => onChoose(select.value));
}
