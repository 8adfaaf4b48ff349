// The layers (#layers in index.html, whose fieldset the variable, style, second variable and
// section controls share): the volume, the buildings (and a scenario difference's B buildings)
// and the wind, each shown or hidden, with the colour bars of its layer (index.html's
// #legend-box [data-layer]). The address: `hide` (the layers hidden).
const byId = (id) => document.getElementById(id);

export const layersPanel = {
  name: 'layers',
  keys: [
    {
      name: 'hide',
      defaults: { hidden: [] },
      parse(query, state) {
        state.hidden = query.get('hide') ? query.get('hide').split(',').filter(Boolean) : [];
      },
      format: ({ hidden }) => (hidden?.length ? [['hide', hidden.join(',')]] : []),
    },
  ],
  mount({ dataset, scene, state, current, share }) {
    wireLayers({
      layers: {
        temperature: byId('volume'),
        buildings: byId('buildings'),
        'buildings-b': byId('buildings-b'),
        wind: scene.wind,
      },
      hidden: state.hidden,
      coverMissing: Boolean(dataset.buildingsCoverMissing),
      onChange: (hidden) => {
        current.hidden = hidden;
        share();
      },
    });
    return null;
  },
};

/**
 * @param {object} options layers ({ temperature, buildings, wind }: elements or null), hidden
 *   (names hidden by the address), coverMissing (dataset.buildingsCoverMissing), onChange(hidden)
 */
function wireLayers({ layers, hidden, coverMissing, onChange }) {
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
    const show = () => {
      element?.setAttribute('render', String(box.checked));
      // a layer's colour bars go with it
      for (const legend of document.querySelectorAll(`#legend-box [data-layer="${name}"]`))
        legend.classList.toggle('layer-off', !box.checked);
    };
    if (element) show();
    box.addEventListener('change', () => {
      show();
      maskOcclusion();
      onChange(
        Object.keys(layers).filter((layer) => layers[layer] && !byId(`layer-${layer}`).checked),
      );
    });
  }
  maskOcclusion();
}
