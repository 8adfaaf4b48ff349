// The dataset slice view: opens a dataset folder (?dataset=URL, default the sample), shows one
// horizontal level of one variable at one time step in physical units, with a legend and a
// probe under the mouse, isolines and the buildings' outlines. It reads the atlas PNGs exactly as
// the contract lays them out.
import { atlasPixel } from '../shared/atlasLayout.js';
import { decodeValue, MISSING_CODE } from '../shared/valueEncoding.js';
import { sectionColours } from '../shared/sectionColours.js';
import { codeQuantum, formatMeasured } from '../shared/valueFormat.js';
import { openPageDataset } from './datasetLoader.js';
import { drawContours } from './sliceContours.js';
import { imagePixels } from '../frames/imagePixels.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

const images = new Map();
// the dataset folder's URL, once main() has checked the address
let base;

function showError(message) {
  const banner = $('banner');
  banner.textContent = message;
  banner.hidden = false;
  console.error(message);
}

/**
 * The RGBA pixels of a frame's atlas, decoded once and kept: fetched (a dataset of another site
 * that allows it opens too) and decoded exactly, without colour management, as the 3D view does.
 */
async function atlasPixels(path, atlas) {
  if (!images.has(path)) {
    images.set(
      path,
      (async () => {
        const url = new URL(path, base);
        let image;
        try {
          const response = await fetch(url);
          if (!response.ok) throw new Error(`HTTP ${response.status}`);
          image = await imagePixels(await response.blob(), { where: `The frame ${url}` });
        } catch (error) {
          throw new Error(`Cannot load the frame ${url} (${error.message})`, { cause: error });
        }
        if (image.width !== atlas.width || image.height !== atlas.height)
          throw new Error(
            `The frame ${url} is ${image.width}×${image.height} pixels, but dataset.json's atlas says ${atlas.width}×${atlas.height}; convert the dataset again`,
          );
        return image;
      })(),
    );
  }
  return images.get(path);
}

function describe(dataset) {
  const { grid } = dataset;
  const facts = {
    Grid: `${grid.dimensions.join(' × ')} cells of ${grid.spacing.join(' × ')}`,
    Origin: grid.origin.join(', '),
    CRS: grid.crs ?? 'local',
    Frames: `${dataset.times.length}, ${dataset.times.at(-1)} s`,
  };
  for (const [name, variable] of Object.entries(dataset.variables)) {
    facts[name] =
      `${variable.range.map((v) => +v.toPrecision(5)).join(' … ')} ${variable.units ?? ''}`;
  }
  $('facts').replaceChildren(
    ...Object.entries(facts).flatMap(([term, value]) => {
      const dt = document.createElement('dt');
      dt.textContent = term;
      const dd = document.createElement('dd');
      dd.textContent = value;
      return [dt, dd];
    }),
  );
}

/** The values of a horizontal level of a variable's frame (a vector's component or speed). */
function levelValues(dataset, variable, component, pixels, k) {
  const [nx, ny] = dataset.grid.dimensions;
  const channel = variable.kind === 'vector' ? variable.components.indexOf(component) : 0;
  const range = variable.range;
  const values = new Float32Array(nx * ny);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const [column, row] = atlasPixel(dataset.atlas, i, j, k);
      const p = 4 * (row * pixels.width + column);
      if (component === 'speed') {
        const codes = [pixels.data[p], pixels.data[p + 1], pixels.data[p + 2]];
        values[i + nx * j] = codes.every((c) => c === MISSING_CODE)
          ? NaN
          : Math.hypot(...codes.map((c) => decodeValue(c, range)));
      } else values[i + nx * j] = decodeValue(pixels.data[p + channel], range);
    }
  }
  return values;
}

/**
 * The level's colours: a signed quantity (u, v, w, an anomaly: a range across 0) through the
 * diverging map, symmetric about 0, white at 0; others through viridis (as the sections').
 */
function levelScale(shownRange) {
  const [low, high] = shownRange;
  const reach = Math.max(-low, high);
  return low < 0 && high > 0
    ? sectionColours({ range: [-reach, reach], diverging: true })
    : sectionColours({ range: shownRange, diverging: false });
}

/** The level's picture, north up (voxel row j = 0, the south edge, at the bottom). */
function paintLevel(slice, values, [nx, ny], scale) {
  const image = new ImageData(nx, ny);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++)
      image.data.set(scale.colour(values[i + nx * j]), 4 * ((ny - 1 - j) * nx + i));
  slice.getContext('2d').putImageData(image, 0, 0);
}

function drawLegend(scale, units) {
  const legend = $('legend').getContext('2d');
  for (let x = 0; x < 300; x++) {
    const code = 1 + Math.round((x / 299) * 254);
    legend.fillStyle = `rgb(${scale.table.slice(4 * code, 4 * code + 3).join(',')})`;
    legend.fillRect(x, 0, 1, 16);
  }
  const shownRange = scale.range;
  const unit = units ? ` ${units}` : '';
  $('legend-low').textContent = `${+shownRange[0].toPrecision(5)}${unit}`;
  $('legend-high').textContent = `${+shownRange[1].toPrecision(5)}${unit}`;
}

/** Draws the level, frame and component the inputs ask for; resolves with what is shown. */
async function render(dataset, slice) {
  const [nx, ny] = dataset.grid.dimensions;
  const variable = dataset.variables[$('variable').value];
  const k = Number($('level').value);
  const t = Number($('frame').value);
  const { origin, spacing, levels } = dataset.grid;
  const z = origin[2] + (Array.isArray(levels) ? levels[k] : (k + 0.5) * spacing[2]);
  $('level-value').textContent = `k = ${k}, z = ${z} m`;
  $('frame-value').textContent = `t = ${dataset.times[t]} s`;
  const pixels = await atlasPixels(variable.frames[t], dataset.atlas);
  const component = $('component').value;
  const range = variable.range;
  const shownRange =
    component === 'speed'
      ? [0, Math.max(Math.abs(range[0]), Math.abs(range[1])) * Math.sqrt(3)]
      : range;
  const values = levelValues(dataset, variable, component, pixels, k);
  const scale = levelScale(shownRange);
  paintLevel(slice, values, [nx, ny], scale);
  const svg = $('contours');
  svg.hidden = !$('show-contours').checked;
  const contours = svg.hidden ? null : drawContours(svg, values, [nx, ny], scale.range);
  drawLegend(scale, variable.units);
  return { values, variable, component, shownRange: scale.range, contours, range };
}

/**
 * The value under the mouse, in #probe; returns refresh(), which says it again for the level
 * drawn now (another variable, level or frame under a still mouse), not the last one's.
 */
function wireProbe(slice, dataset, shown) {
  const [nx, ny] = dataset.grid.dimensions;
  let cell = null;
  const say = () => {
    const current = shown();
    if (!current || !cell) return;
    const [i, j] = cell;
    const value = current.values[i + nx * j];
    const x = dataset.grid.origin[0] + (i + 0.5) * dataset.grid.spacing[0];
    const y = dataset.grid.origin[1] + (j + 0.5) * dataset.grid.spacing[1];
    // decoded from the atlas's codes: printed to their step
    const text = formatMeasured(value, codeQuantum(current.range));
    $('probe').textContent =
      `x ${x}, y ${y}: ${Number.isNaN(value) ? 'building / missing' : `${text} ${current.variable.units ?? ''}`}`;
  };
  slice.addEventListener('mousemove', (event) => {
    const box = slice.getBoundingClientRect();
    const i = Math.floor(((event.clientX - box.left) / box.width) * nx);
    const j = ny - 1 - Math.floor(((event.clientY - box.top) / box.height) * ny);
    if (i < 0 || j < 0 || i >= nx || j >= ny) return;
    cell = [i, j];
    say();
  });
  return say;
}

async function main() {
  const opened = await openPageDataset(params.get('dataset') ?? 'datasets/sample', {
    banner: $('banner'),
  });
  base = opened.base;
  const { dataset } = opened;
  $('dataset-name').textContent = dataset.name;
  document.title = `Canyon: ${dataset.name}`;
  describe(dataset);
  const [nx, ny, nz] = dataset.grid.dimensions;
  const variableSelect = $('variable');
  variableSelect.replaceChildren(
    ...Object.keys(dataset.variables).map((name) => new Option(name, name)),
  );
  $('level').max = String(nz - 1);
  $('frame').max = String(dataset.times.length - 1);
  const slice = $('slice');
  slice.width = nx;
  slice.height = ny;
  let current = null;

  const updateComponents = () => {
    const variable = dataset.variables[variableSelect.value];
    const components =
      variable.kind === 'vector' ? [...variable.components, 'speed'] : [variableSelect.value];
    $('component').replaceChildren(...components.map((name) => new Option(name, name)));
    $('component').disabled = components.length === 1;
  };
  const refreshProbe = wireProbe(slice, dataset, () => current);
  const draw = async () => {
    current = await render(dataset, slice);
    refreshProbe();
  };
  const rerender = () => draw().catch((error) => showError(error.message));
  variableSelect.addEventListener('change', () => {
    updateComponents();
    rerender();
  });
  for (const id of ['component', 'level', 'frame']) $(id).addEventListener('input', rerender);
  $('show-contours').addEventListener('change', rerender);
  updateComponents();
  await draw();
  document.body.dataset.ready = 'true';
}

main().catch((error) => {
  showError(error.message);
  document.body.dataset.ready = 'error';
});
