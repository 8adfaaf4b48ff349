// The volume source of a streamed frame (shaders/sources/bricks.glsl): the bricks a view needs,
// at the level of detail it needs them, in one pool texture found through an indirection table
// per frame (src/render/bricks/). It prepares the view's tables each draw; a coarse brick's
// sample stands for several steps, so the march strides through it. The page's indicator says
// what is resident.
import { showBrickIndicator } from '../brickIndicator.js';

export const brickSource = {
  name: 'bricks',
  chunk: 'sources/bricks',
  prepare(context) {
    const { gl, frame, description } = context;
    if (!frame.bricks) return null;
    const drawn = brickViews(context);
    if (!drawn) return { waiting: true };
    const { stream, views, detail } = drawn;
    const mask = description.missing !== 'occluded';
    return {
      defines: { SOURCE_STRIDES: true },
      mask,
      blocks: null,
      detail,
      bind({ texture, uniforms }) {
        const pool = stream.pool.texture(mask ? 'mask' : 'occluded');
        texture(4, gl.TEXTURE_3D, pool, uniforms.u_volume);
        texture(5, gl.TEXTURE_3D, pool, uniforms.u_volumeNext);
        texture(0, gl.TEXTURE_3D, views[0].texture, uniforms.u_bricks);
        texture(1, gl.TEXTURE_3D, (views[1] ?? views[0]).texture, uniforms.u_bricksNext);
        gl.uniform1f(uniforms.u_brickSize, stream.grid.brick);
        gl.uniform3fv(uniforms.u_poolSize, stream.pool.size);
        gl.uniform3iv(uniforms.u_brickCount, stream.grid.levels[0].count);
      },
    };
  },
};

/**
 * The bricks of a streamed frame and the one it blends into for this view (brickStream.js),
 * or null while they have nothing to draw.
 */
function brickViews({
  gl,
  textures,
  description,
  frame,
  next,
  matrices,
  viewport,
  visible,
  volume,
  x3dElem,
}) {
  const stream = frame.bricks;
  const frames = next !== frame && next.bricks === stream ? [frame.time, next.time] : [frame.time];
  const prefetch = [];
  for (const url of [description.nextUrl, ...description.prefetch]) {
    const entry = url && textures.atlas(url);
    if (entry?.bricks === stream && !frames.includes(entry.time)) prefetch.push(entry.time);
  }
  const matrix = matrices.modelToClip.toGL();
  const camera = {
    modelToClip: matrix,
    boxSize: description.boxSize,
    viewport,
    // the eye in model coordinates: where the clip space's w vanishes (none: orthographic)
    eye: eyeOf(matrices.clipToModel.toGL()),
    key: `${Array.from(matrix, (v) => v.toPrecision(5)).join()}|${viewport[0]}x${viewport[1]}`,
  };
  const kind = description.missing === 'occluded' ? 'occluded' : 'mask';
  const views = stream.draw(gl, {
    frames,
    prefetch,
    camera,
    visible,
    kind,
    budget: description.budget,
  });
  if (!views) {
    showBrickIndicator(x3dElem, volume, null);
    return null;
  }
  const [shown] = views;
  const detail = {
    level: shown.levels[1],
    finest: Math.min(shown.levels[1], shown.bricks.finest),
    levels: shown.levels,
    bricks: {
      ...shown.bricks,
      complete: views.every((view) => view.bricks.complete),
      limited: views.some((view) => view.bricks.limited),
    },
  };
  showBrickIndicator(x3dElem, volume, detail);
  return { stream, views, detail };
}

/** The eye of a view in model coordinates (clip-to-model, column-major), null when orthographic. */
function eyeOf(m) {
  // the clip-space point (0, 0, -1, 0) is the eye of a perspective projection
  const [x, y, z, w] = [0, 1, 2, 3].map((i) => -m[8 + i]);
  return Math.abs(w) < 1e-12 ? null : [x / w, y / w, z / w];
}
