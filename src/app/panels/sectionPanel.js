// The horizontal section: a plane at a height above the ground (by default 2 m, the pedestrian
// level urban-climate studies report) coloured by the variable in the frame shown, through a
// colour map of its own (viridis over the variable's range) with its colour bar, drawn in the
// scene among the buildings (which stand through it; cells inside them are dark grey). The
// section's picture is made from the frame's codes, the layer whose span holds the height.
import { unpackAtlas } from '../../shared/atlasLayout.js';
import { decodeValue } from '../../shared/valueEncoding.js';
import { heightToLayer, gridHeight } from '../../shared/levels.js';
import { viridis } from '../../shared/colorMap.js';
import { imagePixels } from '../../render/imagePixels.js';
import { drawLegend } from '../legend.js';

const byId = (id) => document.getElementById(id);
const MISSING = [40, 40, 40, 255];

/**
 * @param {object} options dataset, variable (its name), frameUrls, time (the TimeControls),
 *   height (metres, from the address) and onChange(height | null) for the address
 * @returns {{ update(): Promise<void>, image: ImageData | null, layer: number | null }}
 */
export function sectionPanel({ dataset, variable, frameUrls, time, height, onChange }) {
  const entry = dataset.variables[variable];
  const { dimensions, spacing } = dataset.grid;
  const [nx, ny, nz] = dimensions;
  const box = byId('layer-section');
  const input = byId('section-height');
  if (height !== null && height !== undefined) {
    box.checked = true;
    input.value = String(height);
  }
  const panel = { image: null, layer: null, frame: null };
  const node = document.createElement('transform');
  node.id = 'section';
  byId('grid-frame').appendChild(node);
  panel.update = async () => {
    const metres = Math.min(Math.max(0, Number(input.value) || 0), gridHeight(dataset.grid));
    node.setAttribute('render', String(box.checked));
    byId('section-legend-box').hidden = !box.checked;
    if (!box.checked) return;
    const index = Math.min(frameUrls.length - 1, Math.floor(time.position));
    const image = await imagePixels(await (await fetch(frameUrls[index])).blob());
    const codes = unpackAtlas(image.data, dataset.atlas, 4, 1);
    const layer = Array.isArray(dataset.grid.levels)
      ? heightToLayer(dataset.grid.levels, metres)
      : metres / spacing[2];
    const k = Math.min(nz - 1, Math.max(0, Math.floor(layer)));
    panel.image = sectionImage(codes, [nx, ny], k, entry.range);
    panel.layer = k;
    panel.frame = index;
    showPlane(node, panel.image, [nx * spacing[0], ny * spacing[1]], metres);
    legend(entry);
  };
  for (const element of [box, input])
    element.addEventListener('change', () => {
      onChange(box.checked ? Number(input.value) : null);
      panel.update();
    });
  return panel;
}

/** The section's picture: north up (image row 0 is the grid's northern row), missing dark grey. */
export function sectionImage(codes, [nx, ny], k, range) {
  const image = new ImageData(nx, ny);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) {
      const code = codes[i + nx * (j + ny * k)];
      const colour =
        code === 0
          ? MISSING
          : [...viridis((decodeValue(code, range) - range[0]) / (range[1] - range[0] || 1)), 255];
      image.data.set(colour, 4 * ((ny - 1 - j) * nx + i));
    }
  return image;
}

/** The plane at `height` over the grid, textured with the picture (cells as sharp squares). */
function showPlane(node, image, [width, depth], height) {
  const canvas = document.createElement('canvas');
  [canvas.width, canvas.height] = [image.width, image.height];
  canvas.getContext('2d').putImageData(image, 0, 0);
  const url = canvas.toDataURL('image/png');
  node.setAttribute('translation', `0 0 ${height}`);
  // no Material: the texture's colours as they are, unlit (the X3D rule)
  node.innerHTML = `<shape><appearance>
<imagetexture url="${url}" repeatS="false" repeatT="false"><textureproperties magnificationFilter="NEAREST_PIXEL" minificationFilter="NEAREST_PIXEL" generateMipMaps="false"></textureproperties></imagetexture></appearance>
<indexedfaceset solid="false" coordIndex="0 1 2 3 -1" texCoordIndex="0 1 2 3 -1"><coordinate point="0 0 0 ${width} 0 0 ${width} ${depth} 0 0 ${depth} 0"></coordinate><texturecoordinate point="0 0 1 0 1 1 0 1"></texturecoordinate></indexedfaceset></shape>`;
}

function legend(entry) {
  const table = new Uint8Array(1024);
  for (let code = 1; code < 256; code++) table.set([...viridis((code - 1) / 254), 255], 4 * code);
  drawLegend(
    byId('section-legend'),
    byId('section-legend-ticks'),
    table,
    [1, 255],
    entry.range,
    entry.units ?? '',
  );
}
