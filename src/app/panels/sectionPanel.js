// Sections: the horizontal one at a height above the ground (by default 2 m, the pedestrian level
// urban-climate studies report) and a vertical one along x or y at a distance from the grid's
// origin, each coloured by the variable in the frame shown through a colour map of their own
// (viridis over the variable's range) with its colour bar, drawn in the scene among the buildings
// (cells inside them are dark grey). Pictures are made from the frame's codes: the layer whose
// span holds the height, and for a vertical section each height's layer (uneven layers at their
// heights). A press on a plane in the 3D view drags it along its normal (the camera stays put);
// each picture drawn is the 'sections' event (the 2D map beside the view draws it). Its controls
// are in the layers' fieldset of index.html (#layer-section, #section-height, #layer-vsection,
// #vsection-axis, #vsection-at), its colour bar in the view's #legend-box (#section-legend-box).
// The address: `section` (metres above the ground) and `vsection` (x:METRES or y:METRES).
import { round } from '../addressKeys.js';
import { decodeValue } from '../../shared/valueEncoding.js';
import { heightToLayer, gridHeight } from '../../shared/levels.js';
import { viridis } from '../../shared/colorMap.js';
import { frameVolume } from '../frameVolume.js';
import { drawLegend } from '../legend.js';
import { wireDrag } from '../sectionDrag.js';

const byId = (id) => document.getElementById(id);
const MISSING = [40, 40, 40, 255];

/**
 * The address: `section`, the horizontal section's height above the ground (m), null when none is
 * shown; `vsection`, the vertical one ({ axis: 'x' | 'y', at: metres from the grid origin }).
 */
const SECTION_KEYS = [
  {
    name: 'section',
    defaults: { section: null },
    parse: parseHeight,
    format: ({ section }) =>
      section !== null && section !== undefined ? [['section', String(round(section, 2))]] : [],
  },
  {
    name: 'vsection',
    defaults: { vsection: null },
    parse: parseVertical,
    format: ({ vsection }) =>
      vsection ? [['vsection', `${vsection.axis}:${round(vsection.at, 2)}`]] : [],
  },
];

export const sectionPanel = {
  name: 'section',
  keys: SECTION_KEYS,
  /** @returns {{ update(): Promise<void>, image: ImageData | null, layer: number | null }} */
  mount({ dataset, variable, frameUrls, scene, state, current, share, panels, on, emit }) {
    const time = panels.time;
    const section = sections({
      x3dElement: scene.x3dElement,
      dataset,
      variable,
      frameUrls,
      time,
      height: state.section,
      vertical: state.vsection,
      onChange: ({ height, vertical }) => {
        current.section = height;
        current.vsection = vertical;
        share();
      },
      onDraw: (drawn) => emit('sections', drawn),
    });
    // a picture per frame: drawn now, and again when the time reaches another frame
    let frame = Math.floor(time.position);
    section.update();
    on('frame', ({ position }) => {
      if (Math.floor(position) === frame) return;
      frame = Math.floor(position);
      section.update();
    });
    return section;
  },
};

function parseHeight(query, state, problems) {
  if (!query.has('section')) return;
  const height = Number(query.get('section'));
  if (query.get('section') !== '' && Number.isFinite(height) && height >= 0) state.section = height;
  else problems.push(`section=${query.get('section')} is not a height in metres ≥ 0; no section`);
}

function parseVertical(query, state, problems) {
  if (!query.has('vsection')) return;
  const [axis, at] = query.get('vsection').split(':');
  if (['x', 'y'].includes(axis) && at !== '' && Number(at) >= 0)
    state.vsection = { axis, at: Number(at) };
  else
    problems.push(
      `vsection=${query.get('vsection')} is not "x:METRES" or "y:METRES"; no vertical section`,
    );
}

/**
 * @param {object} options x3dElement (the scene, for the drag), dataset, variable (its name),
 *   frameUrls, time (the TimeControls), height (metres, from the address), vertical ({ axis, at }
 *   from the address), onChange({ height, vertical }) for the address and onDraw(sections) after
 *   each picture ({ frame, horizontal, vertical }: each null or a section, see `section` below)
 * @returns {{ update(): Promise<void>, image: ImageData | null, layer: number | null }}
 */
function sections({
  x3dElement,
  dataset,
  variable,
  frameUrls,
  time,
  height,
  vertical,
  onChange,
  onDraw = () => {},
}) {
  const entry = dataset.variables[variable];
  const { dimensions, spacing } = dataset.grid;
  const size = [dimensions[0] * spacing[0], dimensions[1] * spacing[1], gridHeight(dataset.grid)];
  const controls = sectionControls(height, vertical, size);
  const panel = { image: null, layer: null, frame: null, vertical: null, dragging: false };
  const planes = ['section', 'vsection'].map((id) => {
    const node = document.createElement('transform');
    node.id = id;
    byId('grid-frame').appendChild(node);
    return node;
  });
  const draw = async () => {
    const shown = controls.placed();
    planes.forEach((node, n) => node.setAttribute('render', String(shown[n] !== null)));
    byId('section-legend-box').hidden = !shown.some(Boolean);
    if (!shown.some(Boolean)) return onDraw({ frame: null, horizontal: null, vertical: null });
    const index = Math.min(frameUrls.length - 1, Math.floor(time.position));
    const region = [];
    if (shown[0]) region.push({ layer: layerAt(dataset.grid, shown[0].metres) });
    if (shown[1]) region.push({ plane: [shown[1].axis, planeCell(dataset.grid, shown[1])] });
    const frame = await frameVolume(
      frameUrls[index],
      dataset.atlas,
      dataset.grid.dimensions,
      region,
    );
    const codes = frame.code;
    panel.frame = index;
    const sections = { frame: index, horizontal: null, vertical: null };
    if (shown[0]) {
      const { metres } = shown[0];
      sections.horizontal = horizontalSection(codes, dataset.grid, metres, entry.range);
      panel.image = sections.horizontal.image;
      panel.layer = sections.horizontal.layer;
      showPlane(planes[0], sections.horizontal, horizontalCorners(size, metres), index);
    }
    if (shown[1]) {
      const { axis, metres } = shown[1];
      sections.vertical = verticalSection(codes, dataset.grid, axis, metres, entry.range);
      panel.vertical = sections.vertical.image;
      showPlane(planes[1], sections.vertical, verticalCorners(size, axis, metres), index);
    }
    legend(entry);
    onDraw(sections);
  };
  panel.update = coalesced(draw);
  const changed = () => {
    onChange(controls.state());
    return panel.update();
  };
  for (const element of controls.elements) element.addEventListener('change', changed);
  if (x3dElement)
    wireDrag(x3dElement, {
      rotation: dataset.grid.rotation ?? 0,
      planes: () =>
        controls
          .placed()
          .map(
            (plane, n) => plane && { ...plane, node: planes[n], extent: planeExtent(size, plane) },
          ),
      onDragging: (dragging) => (panel.dragging = dragging),
      onMove: (n, metres) => controls.move(n, metres) && changed(),
    });
  return panel;
}

/**
 * The section controls of the layers, set from the address: where each plane is now (its axis,
 * 0 x, 1 y, 2 up, and metres along it; null when off), their state for the address, and moves
 * of a plane to metres (rounded to its input's step; true when that changed the input).
 */
function sectionControls(height, vertical, size) {
  const box = byId('layer-section');
  const input = byId('section-height');
  const vbox = byId('layer-vsection');
  const axis = byId('vsection-axis');
  const at = byId('vsection-at');
  if (height !== null && height !== undefined) {
    box.checked = true;
    input.value = String(height);
  }
  if (vertical) {
    vbox.checked = true;
    axis.value = vertical.axis;
    at.value = String(vertical.at);
  } else at.value = String(Math.round(size[0] / 2));
  const verticalAxis = () => (axis.value === 'y' ? 1 : 0);
  return {
    elements: [box, input, vbox, axis, at],
    placed: () => [
      box.checked ? { axis: 2, metres: clamp(input.value, size[2]) } : null,
      vbox.checked ? { axis: verticalAxis(), metres: clamp(at.value, size[verticalAxis()]) } : null,
    ],
    state: () => ({
      height: box.checked ? Number(input.value) : null,
      vertical: vbox.checked ? { axis: axis.value, at: Number(at.value) } : null,
    }),
    move(n, metres) {
      const [field, step, high] = n === 0 ? [input, 0.5, size[2]] : [at, 1, size[verticalAxis()]];
      const value = Math.min(high, Math.max(0, Math.round(metres / step) * step));
      if (Number(field.value) === value) return false;
      field.value = String(value);
      return true;
    },
  };
}

function clamp(value, high) {
  return Math.min(Math.max(0, Number(value) || 0), high);
}

/** Runs `draw` once at a time: calls while it runs ask for one more run after it. */
function coalesced(draw) {
  let running = null;
  let again = false;
  return () => {
    if (running) {
      again = true;
      return running;
    }
    running = (async () => {
      do {
        again = false;
        await draw();
      } while (again);
    })().finally(() => (running = null));
    return running;
  };
}

/** The layer whose span holds a height above the ground. */
function layerAt(grid, metres) {
  const layer = Array.isArray(grid.levels)
    ? heightToLayer(grid.levels, metres)
    : metres / grid.spacing[2];
  return Math.min(grid.dimensions[2] - 1, Math.max(0, Math.floor(layer)));
}

/**
 * A section: its values on a width × height grid of cells (i + width j, j = 0 the bottom row,
 * NaN missing), its picture (row 0 the top), the metres its columns and rows span, and what it is.
 */
function section(values, [width, height], range, extent, facts) {
  const image = new ImageData(width, height);
  for (let j = 0; j < height; j++)
    for (let i = 0; i < width; i++)
      image.data.set(colourOf(values[i + width * j], range), 4 * ((height - 1 - j) * width + i));
  return { values, width, height, image, range, extent, ...facts };
}

/** The cell across `axis` (0: x, 1: y) of a vertical section at `metres` along it. */
function planeCell(grid, { axis, metres }) {
  return Math.min(grid.dimensions[axis] - 1, Math.floor(metres / grid.spacing[axis]));
}

/** The horizontal section at a height: the layer holding it, north up (codes(i, j, k)). */
function horizontalSection(codes, grid, metres, range) {
  const [nx, ny] = grid.dimensions;
  const k = layerAt(grid, metres);
  const values = new Float32Array(nx * ny);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) values[i + nx * j] = valueOf(codes(i, j, k), range);
  const extent = [
    [0, nx * grid.spacing[0]],
    [0, ny * grid.spacing[1]],
  ];
  return section(values, [nx, ny], range, extent, { kind: 'horizontal', metres, layer: k });
}

/**
 * A vertical section at `metres` along `axis`: along the other horizontal axis, rows from the
 * bottom of the grid up (even layers one row each; uneven ones resampled by height, four rows a
 * layer at most).
 */
function verticalSection(codes, grid, axis, metres, range) {
  const [nx, ny, nz] = grid.dimensions;
  const cell = planeCell(grid, { axis, metres });
  const across = axis === 0 ? ny : nx;
  const uneven = Array.isArray(grid.levels);
  const rows = uneven ? Math.min(4 * nz, 1024) : nz;
  const top = gridHeight(grid);
  const values = new Float32Array(across * rows);
  for (let r = 0; r < rows; r++) {
    const k = uneven ? layerAt(grid, (top * (r + 0.5)) / rows) : r;
    for (let c = 0; c < across; c++) {
      const [i, j] = axis === 0 ? [cell, c] : [c, cell];
      values[c + across * r] = valueOf(codes(i, j, k), range);
    }
  }
  const extent = [
    [0, across * grid.spacing[1 - axis]],
    [0, top],
  ];
  return section(values, [across, rows], range, extent, { kind: 'vertical', axis, metres, cell });
}

function valueOf(code, range) {
  return code === 0 ? NaN : decodeValue(code, range);
}

function colourOf(value, range) {
  if (Number.isNaN(value)) return MISSING;
  return [...viridis((value - range[0]) / (range[1] - range[0] || 1)), 255];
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

/** The box a plane covers (grid metres, [low, high] per axis; flat along its own axis). */
function planeExtent(size, { axis, metres }) {
  return size.map((extent, a) => (a === axis ? [metres, metres] : [0, extent]));
}

/**
 * A plane through four corners (grid metres), textured with the section's picture, cells as
 * sharp squares. The same picture moved (a drag within one layer) only moves the corners.
 */
function showPlane(node, { image, kind, layer, axis, cell }, corners, frame) {
  const key = `${frame} ${kind} ${layer ?? ''} ${axis ?? ''} ${cell ?? ''}`;
  const coordinate = node.querySelector('coordinate');
  if (node.dataset.picture === key && coordinate) {
    coordinate.setAttribute('point', corners.flat().join(' '));
    return;
  }
  node.dataset.picture = key;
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
