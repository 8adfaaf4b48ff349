// The X3D markup of a dataset folder's scene (the dataset.json contract): its buildings inline and
// one VolumeData of a variable, under the Transform that turns geographic z-up content y-up, with
// an oblique overview camera. Pages that open any dataset (the app, the benchmark, the golden
// images) write this one scene, so they all show the same thing. Ids in the markup: `volume`,
// `style`, `view`, `buildings`, and `grid-frame`, the Transform whose children are in the grid's
// frame (metres east, north, up from the grid origin). With a second variable, the volume's style
// is a composition: `style` (the first's opacity map), then `blend` (a BlendedVolumeStyle of the
// second's atlas, classified by `style-b`, drawn over the first sample by sample). The grid
// frame's `scale` stretches its heights (the vertical exaggeration of a flat domain): everything
// in it, the volume, buildings, wind and the sections the viewer adds, stretches together.
import {
  GEOGRAPHIC_ROTATION,
  geographicToWorld,
  lookAtOrientation,
  overviewViewpoint,
} from './viewpoint.js';
import { framedRegion } from './framedRegion.js';
import { gridHeight } from './levels.js';
import { fromGridFrame } from './gridRotation.js';
import { blendsSecond, viewStyleMarkup } from './viewStyles.js';
import { storeOnly, variableFrames } from './dataset/frames.js';

/** Text safe inside a double-quoted XML/HTML attribute. */
export function attribute(value) {
  return String(value)
    .replace(/&/g, '&amp;')
    .replace(/"/g, '&quot;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;');
}

/** A number as markup text; anything else (a string smuggling markup, NaN) is refused. */
function number(value) {
  if (typeof value !== 'number' || !Number.isFinite(value))
    throw new TypeError(`scene markup: expected a finite number, found ${JSON.stringify(value)}`);
  return String(value);
}

/** Numbers as a space-separated markup list. */
function numbers(values) {
  return Array.from(values, number).join(' ');
}

/** The atlas attributes of an <ImageTextureAtlas> for a dataset's layout. */
function atlasAttributes(atlas) {
  return `numberOfSlices="${number(atlas.numberOfSlices)}" slicesOverX="${number(atlas.slicesOverX)}" slicesOverY="${number(atlas.slicesOverY)}"`;
}

/**
 * The map-frame box (east, north, up from the grid origin) the dataset's grid covers: the grid
 * itself, or for a grid turned on the map (grid.rotation) the box around its turned corners.
 */
export function sceneBox(dataset) {
  const size = gridSize(dataset);
  const rotation = dataset.grid.rotation ?? 0;
  const corners = [
    [0, 0],
    [size[0], 0],
    [0, size[1]],
    [size[0], size[1]],
  ].map((corner) => fromGridFrame(corner, rotation));
  const min = [0, 1].map((a) => Math.min(...corners.map((corner) => corner[a])));
  const max = [0, 1].map((a) => Math.max(...corners.map((corner) => corner[a])));
  return { min: [...min, 0], max: [...max, size[2]] };
}

/**
 * The first view of a dataset: the Viewpoint's fields (overviewViewpoint's, in the y-up world)
 * with its near and far planes, and `frames`, the world box it frames (the top view's).
 * framing 'box' frames the whole grid (the benchmark's standard view, which its vtk.js peer draws
 * too); 'region' the buildings and the air about them (framedRegion.js), the viewer's. Heights are
 * stretched by `exaggerate`, as the grid frame draws them.
 * @param {object} dataset dataset.json
 * @param {number} aspect the view's width over its height
 * @param {{ framing?: 'box'|'region', exaggerate?: number }} [options]
 */
export function datasetOverview(dataset, aspect, { framing = 'box', exaggerate = 1 } = {}) {
  const box = sceneBox(dataset);
  const region = framing === 'region' ? framedRegion(box, dataset) : box;
  const stretched = ({ min, max }) =>
    [min, max].map(([east, north, up]) => [east, north, up * exaggerate]);
  const [min, max] = stretched(region);
  const view = overviewViewpoint(min, max, aspect);
  // near as the region needs, far enough for the whole box (a small district in a large domain)
  const whole = region === box ? view : overviewViewpoint(...stretched(box), aspect);
  const corners = [min, max].map(geographicToWorld);
  return {
    ...view,
    zNear: view.distance / 50,
    zFar: Math.max(view.distance, whole.distance) * 3,
    // (+ 0: north 0 is the world's −0)
    frames: {
      min: [0, 1, 2].map((a) => Math.min(corners[0][a], corners[1][a]) + 0),
      max: [0, 1, 2].map((a) => Math.max(corners[0][a], corners[1][a]) + 0),
    },
  };
}

/** The box of a dataset's grid in metres (east, north, up). */
export function gridSize(dataset) {
  const { dimensions, spacing } = dataset.grid;
  return [dimensions[0] * spacing[0], dimensions[1] * spacing[1], gridHeight(dataset.grid)];
}

/** The levels attribute of a dataset's VolumeData (layers at their heights), or nothing. */
function levelsAttribute(grid) {
  return Array.isArray(grid.levels) ? ` levels="${numbers(grid.levels)}"` : '';
}

/**
 * The inner markup of an <x3d> element for a dataset.
 * @param {object} dataset parsed dataset.json
 * @param {string} base the folder's URL, ending in '/'
 * @param {object} options variable (default: the first scalar), frame, width and height (for the
 *   camera's aspect), buildings (draw them), sampleDistance (voxels), background (RGB 0..1),
 *   camera ({ eye, target, up } in the world; default the oblique overview), wind (add the
 *   dataset's wind as a VolumeData with a StreamLineFlowStyle, id `wind`, `windStyle`; its
 *   attributes as an object, e.g. { render: 'false' }), second (a second scalar variable drawn over
 *   the first in the same volume), style (how the volume is drawn: a key of VIEW_STYLES in
 *   src/shared/viewStyles.js, default 'opacity'), iso (the isosurface's value, in units),
 *   framing (the overview's: 'box', the default, or 'region', see datasetOverview) and exaggerate
 *   (the grid frame's vertical scale, default 1)
 */
export function datasetSceneMarkup(dataset, base, options = {}) {
  const {
    variable = Object.keys(dataset.variables).find(
      (name) => dataset.variables[name].kind === 'scalar',
    ),
    frame = 0,
    width = 800,
    height = 600,
    buildings = true,
    sampleDistance = 0.5,
    background = [0, 0, 0],
    camera = null,
    wind = null,
    second = null,
    style = 'opacity',
    iso = null,
    framing = 'box',
    exaggerate = 1,
  } = options;
  const entry = dataset.variables[variable];
  if (!entry)
    throw new Error(
      `${base}dataset.json has no variable "${variable}" (it has: ${Object.keys(dataset.variables).join(', ')})`,
    );
  const size = gridSize(dataset);
  const overview = datasetOverview(dataset, width / height, { framing, exaggerate });
  const view = camera
    ? {
        ...overview,
        position: camera.eye,
        orientation: lookAtOrientation(camera.eye, camera.target, camera.up),
        centre: camera.target,
      }
    : overview;
  const url = (relative) => attribute(`${base}${relative}`);
  const buildingsInline =
    buildings && dataset.buildings
      ? `<inline id="buildings" url="${url(dataset.buildings)}"></inline>`
      : '';
  // a scenario difference carries B's buildings too, hidden until asked for
  const buildingsB =
    buildings && dataset.difference?.buildingsB
      ? `<inline id="buildings-b" render="false" url="${url(dataset.difference.buildingsB)}"></inline>`
      : '';
  const missing = buildingsInline && dataset.buildingsCoverMissing === true ? 'occluded' : 'mask';
  const blend = second && blendsSecond(style) ? blendMarkup(dataset, second, frame, url) : '';
  const drawn = viewStyleMarkup(style, { iso, range: entry.range, blend });
  return `<scene>
<environment frustumCulling="false"></environment>
<background skyColor="${numbers(background)}"></background>
<directionalLight direction="-0.5 -0.8 -0.3" intensity="0.8"></directionalLight>
<viewpoint id="view" position="${numbers(view.position)}" orientation="${numbers(view.orientation)}" fieldOfView="${number(view.fieldOfView)}" centerOfRotation="${numbers(view.centre)}" zNear="${number(view.zNear)}" zFar="${number(view.zFar)}"></viewpoint>
<transform rotation="${numbers(GEOGRAPHIC_ROTATION)}"><transform id="grid-frame" rotation="0 0 1 ${number(-((dataset.grid.rotation ?? 0) * Math.PI) / 180)}"${gridFrameScale(exaggerate)}>
${buildingsInline}${buildingsB}
<transform translation="${numbers(size.map((s) => s / 2))}">
<${drawn.element} id="volume" dimensions="${numbers(size)}" sampleDistance="${number(sampleDistance)}" missing="${missing}"${levelsAttribute(dataset.grid)}${drawn.attributes}>
${voxelsMarkup(dataset, variable, frame, url)}
${drawn.markup}
</${drawn.element}>${windMarkup(dataset, wind, url, size)}</transform></transform></transform></scene>`;
}

/** The grid frame's scale attribute: its heights times `exaggerate` (none at 1). */
function gridFrameScale(exaggerate) {
  return exaggerate === 1 ? '' : ` scale="1 1 ${number(exaggerate)}"`;
}

/**
 * The voxels of a variable's frame: its PNG atlas, or its frame of the dataset's Zarr store (an
 * ImageTexture3D, drawn level by level).
 */
function voxelsMarkup(dataset, name, frame, url) {
  const source = url(variableFrames(dataset, name)[frame]);
  if (storeOnly(dataset, name))
    return `<imagetexture3d containerField="voxels" url="${source}"></imagetexture3d>`;
  return `<imagetextureatlas containerField="voxels" url="${source}" ${atlasAttributes(dataset.atlas)}></imagetextureatlas>`;
}

/** The second variable's BlendedVolumeStyle, drawn over the first sample by sample. */
function blendMarkup(dataset, second, frame, url) {
  const entry = dataset.variables[second];
  if (entry?.kind !== 'scalar')
    throw new Error(`the dataset has no scalar variable "${second}" to draw with the first`);
  return `<blendedvolumestyle id="blend" weightFunction1="ONE_MINUS_ALPHA1" weightFunction2="CONSTANT" weightConstant2="1">
${voxelsMarkup(dataset, second, frame, url)}
<opacitymapvolumestyle id="style-b" containerField="renderStyle"></opacitymapvolumestyle></blendedvolumestyle>`;
}

function windMarkup(dataset, wind, url, size) {
  const name = Object.keys(dataset.variables).find((n) => dataset.variables[n].kind === 'vector');
  // the streamlines read a PNG atlas of the wind (a store's vectors are not read yet)
  if (!wind || !name || storeOnly(dataset, name)) return '';
  const attributes = Object.entries(wind)
    .map(([key, value]) => {
      if (!/^[A-Za-z][\w-]*$/.test(key)) throw new TypeError(`scene markup: bad attribute ${key}`);
      return ` ${key}="${attribute(value)}"`;
    })
    .join('');
  return `
<volumedata id="wind" dimensions="${numbers(size)}"${levelsAttribute(dataset.grid)}${attributes}>
${voxelsMarkup(dataset, name, 0, url)}
<streamlineflowstyle id="windStyle"></streamlineflowstyle>
</volumedata>`;
}
