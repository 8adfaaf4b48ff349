// Volume sources, the GPU half: how a frame's voxels reach the ray caster, listed here once (the
// page half, where a frame's codes come from, is src/frames/). The ray caster
// (shaders/volume.frag.glsl) marches one loop in strides; a source gives it the sampler and how
// many steps each sample stands for, as Cesium's voxel shader asks its shape for a step size.
// Each source answers:
//   name        what recordDraw and errors call it
//   chunk       its GLSL, shaders/sources/NAME.glsl (as "sources/NAME"), included as <source>:
//                 vec2 sourceSample(vec3 position, vec3 voxels)  the (code-weighted sum,
//                   validity) at texture coordinates of the grid (the levels already mapped)
//                 void sourceRay(vec3 stepTC)  once a ray, before its first sample
//                 float sourceStride(float advance)  the whole steps the next sample may stand
//                   for, from the last (advance: the steps that one stood for)
//   prepare(context)
//               null when the source does not draw this frame (the next in the list is asked),
//               else { defines, mask, blocks, detail, bind(binder) } or { waiting: true } while
//               it has nothing to draw yet; a source whose samples may stand for several
//               steps defines SOURCE_STRIDES (else sourceStride is never called). context:
//               { gl, textures, description, frame, next (the frame blended into, or frame),
//               layout, matrices ({ modelToClip, clipToModel }), viewport ([width, height]), visible (the codes the transfer
//               function shows, or [0, 1]), volume (the node), x3dElem, texture3D (false with
//               ?canyon-atlas-2d) }
//     mask      whether samples are validity-weighted (MASK_MISSING)
//     blocks    { texture, count } of the empty-space blocks, when the source has them
//     detail    what the frame is drawn at (drawStats.js): null, or { level, finest, … }
//     bind(binder)  its textures and uniforms; binder: { gl, uniforms, texture(unit, target,
//                   texture, location) } on the units 0, 1, 4 and 5 (the ray caster's others
//                   are the scene depth's, the levels', the styles' and the blocks')
// Adding a source is its two files and a line below.
import { brickSource } from './brickSource.js';
import { textureSource } from './textureSource.js';
import { atlasSource } from './atlasSource.js';

// asked in order: a streamed frame's bricks, else a whole 3D texture, else the 2D atlas
export const VOLUME_SOURCES = [brickSource, textureSource, atlasSource];

/** The first source that draws the frame of `context`, prepared, with its chunk (or null). */
export function prepareSource(context) {
  for (const source of VOLUME_SOURCES) {
    const prepared = source.prepare(context);
    if (prepared) return { ...prepared, name: source.name, chunk: source.chunk };
  }
  return null;
}
