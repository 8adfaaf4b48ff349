// Sections: the horizontal one at a height above the ground (by default 2 m, the pedestrian level
// urban-climate studies report) and a vertical one along x or y at a distance from the grid's
// origin, each coloured by the variable in the frame shown, drawn in the scene among the
// buildings (cells inside them are dark grey). Their values are the frame's, decoded from its
// codes and interpolated to the metres asked (sectionValues.js): the horizontal one linearly
// between the centres of the two layers around its height (uneven layers by their heights), the
// vertical one between the two columns of cells around it; below the first layer's centre the
// first layer as it is, and so on (src/shared/sectionSample.js), as their colour bar's name says.
// Their colours are their own: the range of the values the sections shown hold in the frame shown
// (2nd to 98th percentile, src/shared/sectionRange.js), through a diverging map centred on 0 when
// it is signed, else viridis (src/shared/sectionColours.js). The range follows the frame as the
// time plays, and so does the colour bar: a range fixed for the run would need every frame read
// first, and one fixed at the frame the playback started from would saturate later frames. With
// a vector variable (the wind), the horizontal section carries its wind at the same height
// (windSection.js) for the map's arrows. A press on a plane in the 3D view drags it along its
// normal (the camera stays put); each picture drawn is the 'sections' event (the 2D map beside the
// view draws it). Its controls are in the layers' fieldset of index.html (#layer-section,
// #section-height, #layer-vsection, #vsection-axis, #vsection-at), its colour bar in the view's
// #legend-box (#section-legend-box). The address: `section` (metres above the ground) and
// `vsection` (x:METRES or y:METRES).
import { round } from '../addressKeys.js';
import { decodeValue } from '../../shared/valueEncoding.js';
import { gridHeight } from '../../shared/levels.js';
import { axisSample, gridAxis, sampleText } from '../../shared/sectionSample.js';
import { sectionRange } from '../../shared/sectionRange.js';
import { sectionColours } from '../../shared/sectionColours.js';
import { frameVolume } from '../frameVolume.js';
import { horizontalValues, verticalValues } from '../sectionValues.js';
import { windSection } from '../windSection.js';
import { drawLegend, legendName } from '../legend.js';
import { wireDrag } from '../sectionDrag.js';

const byId = (id) => document.getElementById(id);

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
  /** @returns {object} the sections' handle (see `sections` below) */
  mount({ dataset, base, variable, frameUrls, scene, state, current, share, panels, on, emit }) {
    const time = panels.time;
    const windVariable = windOf(dataset);
    const section = sections({
      x3dElement: scene.x3dElement,
      dataset,
      variable,
      frameUrls,
      wind: windVariable?.frames && {
        variable: windVariable,
        urls: windVariable.frames.map((frame) => new URL(frame, base).href),
      },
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
 *   frameUrls, wind ({ variable, urls }: the vector variable and its frames, or null), time (the
 *   TimeControls), height (metres, from the address), vertical ({ axis, at } from the address),
 *   onChange({ height, vertical }) for the address and onDraw(sections) after each picture
 *   ({ frame, horizontal, vertical, colours }: each section null or sectionValues.js's, with its
 *   `image`, `range` and `map`, the horizontal one with its `wind` ({ u, v } in m/s, or null);
 *   colours sectionColours.js's scale)
 * @returns {{ update(): Promise<void>, image: ImageData | null, layer: number | null,
 *   vertical: ImageData | null, frame: number | null, drawn: object | null, dragging: boolean }}
 */
function sections({
  x3dElement,
  dataset,
  variable,
  frameUrls,
  wind,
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
  const panel = { image: null, layer: null, frame: null, vertical: null, drawn: null };
  panel.dragging = false;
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
    const drawn = await readSections(dataset, entry, frameUrls[index], shown);
    drawn.frame = index;
    const { horizontal, vertical: across } = drawn;
    // (a wind frame that fails is the wind panel's to say; the section is drawn without arrows)
    if (horizontal && wind)
      horizontal.wind = await windSection(
        wind.urls[index],
        dataset,
        wind.variable,
        horizontal.sample,
      ).catch(() => null);
    Object.assign(panel, { frame: index, drawn, image: horizontal?.image ?? null });
    Object.assign(panel, { layer: horizontal?.layer ?? null, vertical: across?.image ?? null });
    if (horizontal)
      showPlane(planes[0], horizontal, horizontalCorners(size, horizontal.metres), index);
    if (across)
      showPlane(planes[1], across, verticalCorners(size, across.axis, across.metres), index);
    legend(variable, entry, drawn);
    onDraw(drawn);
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

/** The dataset's vector variable (the wind), or null. */
function windOf(dataset) {
  return Object.values(dataset.variables).find((variable) => variable.kind === 'vector') ?? null;
}

/**
 * The sections shown ([horizontal, vertical] placed, each null or { axis, metres }) of the frame
 * at `url`: their values (decoded, interpolated), then their colours over the range they hold
 * together and their pictures.
 */
async function readSections(dataset, entry, url, [placedHorizontal, placedVertical]) {
  const { grid } = dataset;
  const region = [];
  for (const placed of [placedHorizontal, placedVertical].filter(Boolean)) {
    const { lower, upper } = axisSample(gridAxis(grid, placed.axis), placed.metres);
    for (const cell of new Set([lower, upper]))
      region.push(placed.axis === 2 ? { layer: cell } : { plane: [placed.axis, cell] });
  }
  const frame = await frameVolume(url, dataset.atlas, grid.dimensions, region);
  const value = (i, j, k) => {
    const code = frame.code(i, j, k);
    return code === 0 ? NaN : decodeValue(code, entry.range);
  };
  const horizontal = placedHorizontal && horizontalValues(value, grid, placedHorizontal.metres);
  const vertical =
    placedVertical && verticalValues(value, grid, placedVertical.axis, placedVertical.metres);
  const shown = [horizontal, vertical].filter(Boolean);
  const colours = sectionColours(sectionRange(shown.map((section) => section.values)));
  for (const section of shown)
    Object.assign(section, {
      image: picture(section, colours),
      range: colours.range,
      map: colours.map,
    });
  return { horizontal: horizontal || null, vertical: vertical || null, colours };
}

/** A section's picture (row 0 its top) in the sections' colours. */
function picture({ values, width, height }, { colour }) {
  const image = new ImageData(width, height);
  for (let j = 0; j < height; j++)
    for (let i = 0; i < width; i++)
      image.data.set(colour(values[i + width * j]), 4 * ((height - 1 - j) * width + i));
  return image;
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
 * sharp squares. A new picture replaces the texture's image only; the same one moved only moves
 * the corners.
 */
function showPlane(node, { image, kind, metres, range }, corners, frame) {
  const key = `${frame} ${kind} ${metres} ${range}`;
  const coordinate = node.querySelector('coordinate');
  if (coordinate) coordinate.setAttribute('point', corners.flat().join(' '));
  if (node.dataset.picture === key && coordinate) return;
  node.dataset.picture = key;
  const canvas = document.createElement('canvas');
  [canvas.width, canvas.height] = [image.width, image.height];
  canvas.getContext('2d').putImageData(image, 0, 0);
  const url = canvas.toDataURL('image/png');
  const texture = node.querySelector('imagetexture');
  if (texture && coordinate) return texture.setAttribute('url', url);
  // no Material: the texture's colours as they are, unlit (the X3D rule)
  node.innerHTML = `<shape><appearance>
<imagetexture url="${url}" repeatS="false" repeatT="false"><textureproperties magnificationFilter="NEAREST_PIXEL" minificationFilter="NEAREST_PIXEL" generateMipMaps="false"></textureproperties></imagetexture></appearance>
<indexedfaceset solid="false" coordIndex="0 1 2 3 -1" texCoordIndex="0 1 2 3 -1"><coordinate point="${corners.flat().join(' ')}"></coordinate><texturecoordinate point="0 0 1 0 1 1 0 1"></texturecoordinate></indexedfaceset></shape>`;
}

/**
 * The sections' colour bar over their own range, named by the sections shown (what each draws:
 * "section at 3 m (interpolated from 2 and 6 m)") and their variable.
 */
function legend(variable, entry, { horizontal, vertical, colours }) {
  const where = [
    horizontal ? `section at ${horizontal.metres} m (${sampleText(horizontal.sample)})` : null,
    vertical
      ? `vertical section across ${'xy'[vertical.axis]} at ${vertical.metres} m (${sampleText(vertical.sample, 'cell')})`
      : null,
  ].filter(Boolean);
  byId('section-legend-name').textContent = legendName(where.join(', '), variable, entry.units);
  const [canvas, ticks] = [byId('section-legend'), byId('section-legend-ticks')];
  if (Number.isNaN(colours.range[0])) {
    canvas.getContext('2d').clearRect(0, 0, canvas.width, canvas.height);
    return ticks.replaceChildren('no values: all missing');
  }
  drawLegend(canvas, ticks, colours.table, [1, 255], colours.range, entry.units ?? '');
}
