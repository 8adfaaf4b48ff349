// The segmented style's renderer half (X3D SegmentedVolumeData): the identifiers' atlas at the
// volume's frame (or the one for all frames), the segments switched off, and a style per segment,
// called from shaders/styles/segmented.glsl.
import { bindAtlasLayout, resolveLayout } from '../atlasLayout.js';

const SEGMENTS = 256;

export const segmentedStyle = {
  kind: 'segmented',
  role: 'sample',
  chunk: 'styles/segmented',
  children(style) {
    return style.styles;
  },
  source(prefix, children, chunks) {
    const calls = segmentCalls(children);
    return `vec4 ${prefix}segmentColour(int segment, vec4 colour, Sample s);\n${chunks[this.chunk].replaceAll('STYLE_', prefix)}\nvec4 ${prefix}segmentColour(int segment, vec4 colour, Sample s) {\n${calls}\n  return colour;\n}\n`;
  },
  problems(style) {
    return style.segments.length === 0
      ? [
          'a SegmentedVolumeData has no segmentIdentifiers: give it an ImageTextureAtlas in containerField "segmentIdentifiers"; all its voxels are drawn as segment 0',
        ]
      : [];
  },
  prepare({ textures, frame }, style) {
    if (style.segments.length === 0) return { atlas: null };
    const url = style.segments[Math.min(frame, style.segments.length - 1)];
    const atlas = textures.atlas(url);
    if (atlas.state === 'error') throw new Error(`SegmentedVolumeData: ${atlas.error}`);
    if (atlas.state !== 'ready') return null;
    if (!atlas.texture)
      throw new Error('SegmentedVolumeData: its segmentIdentifiers must be a PNG atlas');
    const layout = resolveLayout(style.atlas, atlas);
    if (typeof layout === 'string') throw new Error(`${url}: ${layout}`);
    return { atlas, layout };
  },
  bind({ gl, uniform, texture }, { atlas, layout }, style) {
    const disabled = new Uint32Array(SEGMENTS / 32);
    style.segmentEnabled.forEach((on, n) => {
      if (!on && n < SEGMENTS) disabled[n >> 5] |= 1 << (n & 31);
    });
    gl.uniform1uiv(uniform('disabled[0]'), disabled);
    if (!atlas) return;
    texture('segments', atlas.texture);
    bindAtlasLayout(gl, uniform, atlas, layout);
  },
};

/** The calls of the segments' styles: segment n → style n (none where its style is off). */
function segmentCalls(children) {
  return children
    .map((child, n) =>
      child ? `  if (segment == ${n}) return ${child.prefix}apply(colour, s);` : '',
    )
    .filter(Boolean)
    .join('\n');
}
