// The render styles of the ray caster, one module each (its renderer half here, its GLSL chunk in
// shaders/styles/, its node in nodes/), listed once. A style module exports
//   kind                        what its node's describeStyle() says ({ kind, … })
//   chunk                       the name of its GLSL chunk in src/render/shaders.js, which
//                               provides RayState, styleBegin, styleDone, styleSample,
//                               styleSampleLast and styleEnd for volume.frag.glsl's ray march
//   prepare(textures, style, sampleDistance)
//                               what it needs on the GPU, or null while that loads
//   defines(style)              its #defines (part of the program's cache key)
//   bind({ gl, uniforms, bindTexture }, prepared, style)
//                               its uniforms and textures (units 2 and 7 up are free for styles)
// Adding a style is its three files and a line below.
import { opacityMapStyle } from './opacityMap.js';
import { projectionStyle } from './projection.js';

export const RENDER_STYLES = Object.fromEntries(
  [opacityMapStyle, projectionStyle].map((style) => [style.kind, style]),
);
