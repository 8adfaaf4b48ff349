// The volume source of a 2D atlas: a frame's slices tiled in one RG8 texture, as its PNG holds
// them (shaders/sources/atlas.glsl). The slowest source (two bilinear fetches a sample) but the
// one every image frame has: it draws what no 3D texture can (?canyon-atlas-2d, fractional tiles,
// a volume beyond the GPU's 3D textures). Always validity-weighted.
export const atlasSource = {
  name: 'atlas',
  chunk: 'sources/atlas',
  prepare({ gl, frame, next }) {
    if (!frame.texture || !next.texture) return null;
    return {
      defines: {},
      mask: true,
      blocks: null,
      detail: null,
      bind({ texture, uniforms }) {
        texture(0, gl.TEXTURE_2D, frame.texture, uniforms.u_atlas);
        texture(1, gl.TEXTURE_2D, next.texture, uniforms.u_atlasNext);
        gl.uniform2f(uniforms.u_atlasSize, frame.width, frame.height);
      },
    };
  },
};
