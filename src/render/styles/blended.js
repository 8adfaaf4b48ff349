// The blended style's renderer half (X3D BlendedVolumeStyle): the second volume's atlas at the
// parent's frame (and the next one, for blended playback), its layout, and the two weights. The
// style inside it (the second volume's classification) is an instance of its own, called from
// shaders/styles/blended.glsl with the second volume's sample.
import { bindAtlasLayout, resolveLayout } from '../atlasLayout.js';
import { opacityMapStyle } from './opacityMap.js';

const FUNCTIONS = ['CONSTANT', 'ALPHA0', 'ALPHA1', 'ONE_MINUS_ALPHA0', 'ONE_MINUS_ALPHA1'];

export const blendedStyle = {
  kind: 'blended',
  role: 'sample',
  chunk: 'styles/blended',
  children(style) {
    // the second volume's classification: its style, or (none, or off) the default
    return [
      style.style?.enabled !== false
        ? (style.style ?? opacityMapStyle.defaultStyle)
        : opacityMapStyle.defaultStyle,
    ];
  },
  source(prefix, [inner], chunks) {
    return chunks['styles/blended']
      .replaceAll('STYLE_', prefix)
      .replaceAll('INNER_apply', `${inner.prefix}apply`)
      .replaceAll('INNER_INITIAL', inner.classifies ? 'vec4(0.0)' : 'rampColour(other)');
  },
  /** Weight functions the renderer draws; the others are reported and drawn as CONSTANT. */
  problems(style) {
    return style.weights
      .filter((weight) => !FUNCTIONS.includes(weight.function))
      .map(
        (weight, n) =>
          `BlendedVolumeStyle weightFunction${n + 1}="${weight.function}" is not drawn by Canyon (it draws ${FUNCTIONS.join(', ')}); drawn as CONSTANT`,
      );
  },
  prepare({ textures, frame, blend }, style) {
    if (style.frames.length === 0)
      throw new Error(
        'a BlendedVolumeStyle has no voxels: give it an ImageTextureAtlas in containerField "voxels"',
      );
    const index = Math.min(frame, style.frames.length - 1);
    const url = style.frames[index];
    const nextUrl = style.frames[Math.min(index + 1, style.frames.length - 1)];
    const atlas = textures.atlas(url);
    const next = blend > 0 && nextUrl !== url ? textures.atlas(nextUrl) : atlas;
    if (atlas.state === 'error') throw new Error(`BlendedVolumeStyle: ${atlas.error}`);
    if (atlas.state !== 'ready' || next.state !== 'ready') return null;
    if (!atlas.texture || !next.texture)
      throw new Error(
        "BlendedVolumeStyle: its voxels must be PNG atlases (a Zarr store frame is drawn only as a VolumeData's own voxels)",
      );
    const layout = resolveLayout(style.atlas, atlas);
    if (typeof layout === 'string') throw new Error(`${url}: ${layout}`);
    return { atlas, next, layout, blend: next === atlas ? 0 : blend };
  },
  bind({ gl, uniform, texture }, { atlas, next, layout, blend }, style) {
    texture('atlas', atlas.texture);
    texture('atlasNext', next.texture);
    gl.uniform1f(uniform('frameBlend'), blend);
    bindAtlasLayout(gl, uniform, atlas, layout);
    const [first, second] = style.weights;
    gl.uniform2f(uniform('weightConstants'), first.constant, second.constant);
    gl.uniform2i(
      uniform('weightFunctions'),
      Math.max(0, FUNCTIONS.indexOf(first.function)),
      Math.max(0, FUNCTIONS.indexOf(second.function)),
    );
  },
};
