// The render styles of the ray caster, one module each (its renderer half here, its GLSL chunk in
// shaders/styles/, its node in nodes/), listed once. styleProgram.js puts a volume's styles
// together into the ray caster's `<style>` chunk. A style module exports
//   kind        what its node's describeStyle() says ({ kind, enabled, … })
//   role        'sample': it makes or changes each sample's colour (opacity map, blend, …), and
//               is composed with others and composited front to back; 'ray': it makes the whole
//               ray's colour (projections), alone
//   chunk       its GLSL file shaders/styles/NAME.glsl, as "styles/NAME". A sample style's chunk
//               defines `vec4 STYLE_apply(vec4 colour, Sample s)`, a ray style's RayState,
//               styleBegin, styleDone, styleSample, styleSampleLast and styleEnd; every name
//               starting STYLE_ is made the instance's own (two opacity maps in one program)
//   classifies  (sample styles) it ignores the colour it is given (an opacity map)
//   children(style)        (optional) the descriptions of the styles inside it
//   source(prefix, places, chunks)
//                          (optional) its GLSL, when it calls the styles inside it (places:
//                          their instances in order, null where one is off)
//   defines(style)         (optional) #defines (part of the program's cache key)
//   prepare(context, style)
//                          what it needs on the GPU, or null while that loads; context:
//                          { textures, sampleDistance, frame, blend }
//   bind(binder, prepared, style)
//                          its uniforms and textures; binder: { gl, uniform(name), texture(name,
//                          texture, target) } with names without their instance prefix
// Adding a style is its three files and a line below.
import { opacityMapStyle } from './opacityMap.js';
import { projectionStyle } from './projection.js';
import { composedStyle } from './composed.js';
import { blendedStyle } from './blended.js';
import { shadedStyle } from './shaded.js';
import { toneMappedStyle } from './toneMapped.js';
import { edgeEnhancementStyle } from './edgeEnhancement.js';
import { silhouetteEnhancementStyle } from './silhouetteEnhancement.js';
import { boundaryEnhancementStyle } from './boundaryEnhancement.js';
import { cartoonStyle } from './cartoon.js';
import { mprStyle } from './mpr.js';
import { isoSurfaceStyle } from './isoSurface.js';
import { segmentedStyle } from './segmented.js';

export const RENDER_STYLES = Object.fromEntries(
  [
    opacityMapStyle,
    projectionStyle,
    composedStyle,
    blendedStyle,
    shadedStyle,
    toneMappedStyle,
    edgeEnhancementStyle,
    silhouetteEnhancementStyle,
    boundaryEnhancementStyle,
    cartoonStyle,
    isoSurfaceStyle,
    segmentedStyle,
    mprStyle,
  ].map((style) => [style.kind, style]),
);

/** The style a VolumeData without one (or with one that cannot be drawn) is drawn with. */
export const DEFAULT_STYLE = opacityMapStyle.defaultStyle;
