// Sections: the horizontal one at a height above the ground (by default 2 m, the pedestrian level
// urban-climate studies report) and a vertical one along x or y at a distance from the grid's
// origin, each coloured by the variable in the frame shown through a colour map of their own
// (viridis over the variable's range) with its colour bar, drawn in the scene among the buildings
// (cells inside them are dark grey). Pictures are made from the frame's codes: the layer whose
// span holds the height, and for a vertical section each height's layer (uneven layers at their
// heights).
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
export function sectionPanel({ dataset, variable, frameUrls, time, height, vertical, onChange }) {
  const entry = dataset.variables[variable];
  const { dimensions, spacing } = dataset.grid;
  const [nx, ny] = dimensions;
  const size = [nx * spacing[0], ny * spacing[1], gridHeight(dataset.grid)];
  const controls = {
    box: byId('layer-section'),
    input: byId('section-height'),
    vbox: byId('layer-vsection'),
    axis: byId('vsection-axis'),
    at: byId('vsection-at'),
  };
  if (height !== null && height !== undefined) {
    controls.box.checked = true;
    controls.input.value = String(height);
  }
  if (vertical) {
    controls.vbox.checked = true;
    controls.axis.value = vertical.axis;
    controls.at.value = String(vertical.at);
  } else controls.at.value = String(Math.round(size[0] / 2));
  const panel = { image: null, layer: null, frame: null, vertical: null };
  const planes = ['section', 'vsection'].map((id) => {
    const node = document.createElement('transform');
    node.id = id;
    byId('grid-frame').appendChild(node);
    return node;
  });
  panel.update = async () => {
    const shown = [controls.box.checked, controls.vbox.checked];
    planes.forEach((node, n) => node.setAttribute('render', String(shown[n])));
    byId('section-legend-box').hidden = !shown.includes(true);
    if (!shown.includes(true)) return;
    const index = Math.min(frameUrls.length - 1, Math.floor(time.position));
    const image = await imagePixels(await (await fetch(frameUrls[index])).blob());
    const codes = unpackAtlas(image.data, dataset.atlas, 4, 1);
    panel.frame = index;
    if (shown[0]) {
      const metres = Math.min(Math.max(0, Number(controls.input.value) || 0), size[2]);
      const k = layerAt(dataset.grid, metres);
      panel.image = sectionImage(codes, [nx, ny], k, entry.range);
      panel.layer = k;
      showPlane(planes[0], panel.image, horizontalCorners(size, metres));
    }
    if (shown[1]) {
      const axis = controls.axis.value === 'y' ? 1 : 0;
      const metres = Math.min(Math.max(0, Number(controls.at.value) || 0), size[axis]);
      const cell = Math.min(dimensions[axis] - 1, Math.floor(metres / spacing[axis]));
      panel.vertical = verticalImage(codes, dataset.grid, axis, cell, entry.range);
      showPlane(planes[1], panel.vertical, verticalCorners(size, axis, metres));
    }
    legend(entry);
  };
  for (const element of Object.values(controls))
    element.addEventListener('change', () => {
      onChange({
        height: controls.box.checked ? Number(controls.input.value) : null,
        vertical: controls.vbox.checked
          ? { axis: controls.axis.value, at: Number(controls.at.value) }
          : null,
      });
      panel.update();
    });
  return panel;
}

/** The layer whose span holds a height above the ground. */
function layerAt(grid, metres) {
  const layer = Array.isArray(grid.levels)
    ? heightToLayer(grid.levels, metres)
    : metres / grid.spacing[2];
  return Math.min(grid.dimensions[2] - 1, Math.max(0, Math.floor(layer)));
}

/**
 * A vertical section's picture: along the other horizontal axis, rows from the top of the grid
 * down (even layers one row each; uneven ones resampled by height, four rows a layer at most).
 */
export function verticalImage(codes, grid, axis, cell, range) {
  const [nx, ny, nz] = grid.dimensions;
  const across = axis === 0 ? ny : nx;
  const uneven = Array.isArray(grid.levels);
  const rows = uneven ? Math.min(4 * nz, 1024) : nz;
  const top = gridHeight(grid);
  const image = new ImageData(across, rows);
  for (let r = 0; r < rows; r++) {
    const k = uneven ? layerAt(grid, top * (1 - (r + 0.5) / rows)) : nz - 1 - r;
    for (let c = 0; c < across; c++) {
      const [i, j] = axis === 0 ? [cell, c] : [c, cell];
      image.data.set(colourOf(codes[i + nx * (j + ny * k)], range), 4 * (r * across + c));
    }
  }
  return image;
}

function colourOf(code, range) {
  if (code === 0) return MISSING;
  return [...viridis((decodeValue(code, range) - range[0]) / (range[1] - range[0] || 1)), 255];
}

/** The corners of the horizontal plane (south-west first, counter-clockwise). */
function horizontalCorners([width, depth], height) {
  return [
    [0, 0, height],
    [width, 0, height],
    [width, depth, height],
    [0, depth, height],
  ];
}

/** The corners of a vertical plane at `metres` along `axis` (its picture's bottom left first). */
function verticalCorners([width, depth, height], axis, metres) {
  return axis === 0
    ? [
        [metres, 0, 0],
        [metres, depth, 0],
        [metres, depth, height],
        [metres, 0, height],
      ]
    : [
        [0, metres, 0],
        [width, metres, 0],
        [width, metres, height],
        [0, metres, height],
      ];
}

/** The section's picture: north up (image row 0 is the grid's northern row), missing dark grey. */
export function sectionImage(codes, [nx, ny], k, range) {
  const image = new ImageData(nx, ny);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++)
      image.data.set(colourOf(codes[i + nx * (j + ny * k)], range), 4 * ((ny - 1 - j) * nx + i));
  return image;
}

/** A plane through four corners (grid metres), textured with the picture, cells as sharp squares. */
function showPlane(node, image, corners) {
  const canvas = document.createElement('canvas');
  [canvas.width, canvas.height] = [image.width, image.height];
  canvas.getContext('2d').putImageData(image, 0, 0);
  const url = canvas.toDataURL('image/png');
  // no Material: the texture's colours as they are, unlit (the X3D rule)
  node.innerHTML = `<shape><appearance>
<imagetexture url="${url}" repeatS="false" repeatT="false"><textureproperties magnificationFilter="NEAREST_PIXEL" minificationFilter="NEAREST_PIXEL" generateMipMaps="false"></textureproperties></imagetexture></appearance>
<indexedfaceset solid="false" coordIndex="0 1 2 3 -1" texCoordIndex="0 1 2 3 -1"><coordinate point="${corners.flat().join(' ')}"></coordinate><texturecoordinate point="0 0 1 0 1 1 0 1"></texturecoordinate></indexedfaceset></shape>`;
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
