// The vtk.js peer drawn in one of the bench's view styles (?style= shaded, mip or iso, ?iso= the
// isosurface's code), for the render benchmark. It is the peer's own page (vtk-page.js of
// ../shared/bench/peers, read-only) unchanged: same data, view, transfer function, buildings and
// window.runBench; this page is copied beside it into the peers install and bundled there
// (vtkStyle.js), catches the renderer and the volume as the peer's page makes them, and once
// that page is ready sets what the style needs, then window.styled. Settings matching Canyon's
// compositions (src/shared/viewStyles.js):
//   shaded  composite blend, shade on with Canyon's lighting without a Material: ambient 0.2,
//           diffuse 1, no specular; the lights of Canyon's bench scene: a white headlight and
//           the directional light of 0.8 (src/shared/sceneMarkup.js), in both renderers
//   mip     maximum-intensity blend; opacity 1 wherever the bench function has any, as Canyon
//           draws the maximum opaque through the opacity map's colour
//   iso     vtk.js has no isosurface blend mode (its modes: composite, maximum, minimum,
//           average, additive, Radon, label-map edges); its nearest, a composite blend, shaded
//           as above, whose opacity steps from 0 to 1 over one code around the isosurface's
//           value, so each ray stops at the first sample past it, and whose colour is the bench
//           function's at that value everywhere, as Canyon colours its surface (else the
//           hotter voxels just behind the step tint it)
/* global window, requestAnimationFrame */
import vtkGenericRenderWindow from '@kitware/vtk.js/Rendering/Misc/GenericRenderWindow';
import vtkVolume from '@kitware/vtk.js/Rendering/Core/Volume';
import vtkLight from '@kitware/vtk.js/Rendering/Core/Light';
import vtkPiecewiseFunction from '@kitware/vtk.js/Common/DataModel/PiecewiseFunction';
import vtkColorTransferFunction from '@kitware/vtk.js/Rendering/Core/ColorTransferFunction';
import './vtk-page.js';

// Canyon's scene light shines along (-0.5, -0.8, -0.3) in X3D's y-up world, under the rotation
// that makes geographic z-up content y-up: (x, y, z) geographic is (x, z, -y) in X3D
const SCENE_LIGHT = [-0.5, 0.3, -0.8];
const SCENE_LIGHT_INTENSITY = 0.8;

const query = new URLSearchParams(window.location.search);
const style = query.get('style') ?? 'opacity';
const [low, high] = (query.get('window') ?? '1:255').split(':').map(Number);
const iso = Number(query.get('iso') ?? (low + high) / 2);

// the peer's page has stopped at its first fetch, so its objects are made after these wrappers
const made = {};
const keep = (factory, name) => {
  const original = factory.newInstance;
  factory.newInstance = (...args) => (made[name] = original(...args));
};
keep(vtkGenericRenderWindow, 'window');
keep(vtkVolume, 'volume');

/** An opacity function of points [code, opacity]. */
function opacityOf(points) {
  const opacity = vtkPiecewiseFunction.newInstance();
  for (const [code, value] of points) opacity.addPoint(code, value);
  return opacity;
}

/** A colour function of the one colour the property's own has at `code`. */
function colourAt(property, code) {
  const rgb = [0, 0, 0];
  property.getRGBTransferFunction(0).getColor(code, rgb);
  const colour = vtkColorTransferFunction.newInstance();
  colour.addRGBPoint(0, ...rgb);
  colour.addRGBPoint(255, ...rgb);
  return colour;
}

/** Shade on, lit as Canyon lights its shaded samples, by the same two lights. */
function shade(renderer, property) {
  property.setShade(true);
  property.setAmbient(0.2);
  property.setDiffuse(1);
  property.setSpecular(0);
  const headlight = vtkLight.newInstance();
  headlight.setLightTypeToHeadLight();
  const directional = vtkLight.newInstance({ intensity: SCENE_LIGHT_INTENSITY });
  directional.setLightTypeToSceneLight();
  directional.setPositional(false);
  directional.setPosition(...SCENE_LIGHT.map((c) => -c));
  directional.setFocalPoint(0, 0, 0);
  renderer.addLight(headlight);
  renderer.addLight(directional);
}

function applyStyle() {
  const renderer = made.window.getRenderer();
  const mapper = made.volume.getMapper();
  const property = made.volume.getProperty();
  if (style === 'shaded') shade(renderer, property);
  else if (style === 'mip') {
    mapper.setBlendModeToMaximumIntensity();
    property.setScalarOpacity(
      0,
      opacityOf([
        [0, 0],
        [low, 0],
        [low + 1, 1],
        [255, 1],
      ]),
    );
  } else if (style === 'iso') {
    shade(renderer, property);
    property.setRGBTransferFunction(0, colourAt(property, iso));
    property.setScalarOpacity(
      0,
      opacityOf([
        [0, 0],
        [iso - 0.5, 0],
        [iso + 0.5, 1],
        [255, 1],
      ]),
    );
  } else if (style !== 'opacity') throw new Error(`no view style "${style}" in the vtk.js page`);
  made.window.getRenderWindow().render();
}

const whenReady = () => {
  if (window.failed) return;
  if (window.ready !== true) return requestAnimationFrame(whenReady);
  try {
    applyStyle();
    window.styled = true;
  } catch (error) {
    window.failed = String(error?.stack ?? error);
  }
};
whenReady();
