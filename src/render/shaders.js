// The shader files, as text (Vite's ?raw imports), by name.
import fullscreenVertex from '../../shaders/fullscreen.vert.glsl?raw';
import boxVertex from '../../shaders/box.vert.glsl?raw';
import volumeFragment from '../../shaders/volume.frag.glsl?raw';
import presentFragment from '../../shaders/present.frag.glsl?raw';
import rayBox from '../../shaders/chunks/rayBox.glsl?raw';
import depthReconstruction from '../../shaders/chunks/depthReconstruction.glsl?raw';
import sampleAtlas from '../../shaders/chunks/sampleAtlas.glsl?raw';
import transferFunction from '../../shaders/chunks/transferFunction.glsl?raw';
import composite from '../../shaders/chunks/composite.glsl?raw';
import opacityMapStyle from '../../shaders/styles/opacityMap.glsl?raw';
import projectionStyle from '../../shaders/styles/projection.glsl?raw';
import blendedStyle from '../../shaders/styles/blended.glsl?raw';
import rampColour from '../../shaders/styles/rampColour.glsl?raw';
import compositingRay from '../../shaders/styles/compositingRay.glsl?raw';

export const SHADERS = { fullscreenVertex, boxVertex, volumeFragment, presentFragment };
export const CHUNKS = {
  rayBox,
  depthReconstruction,
  sampleAtlas,
  transferFunction,
  composite,
  opacityMapStyle,
  projectionStyle,
  blendedStyle,
  rampColour,
  compositingRay,
};
