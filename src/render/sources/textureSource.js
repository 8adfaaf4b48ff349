// The volume source of a whole 3D texture (shaders/sources/texture.glsl): the fast one, one
// trilinear fetch a sample. An image frame's atlas is copied into it once (VolumeTextures.volume);
// a store's frame arrives in it level by level (zarrTextures.js). Missing voxels need no mask when
// the opaque scene hides them (missing="occluded") or when neither frame has any.
export const textureSource = {
  name: 'texture',
  chunk: 'sources/texture',
  prepare({ gl, textures, description, frame, next, layout, texture3D }) {
    if (!texture3D || frame.bricks) return null;
    const volumes = textures.volume(frame, layout);
    const nextVolumes = volumes && next !== frame ? textures.volume(next, layout) : volumes;
    if (!volumes || !nextVolumes) return null;
    const mask = !(
      description.missing === 'occluded' ||
      (volumes.complete && nextVolumes.complete)
    );
    const kind = mask ? 'mask' : 'occluded';
    return {
      defines: {},
      mask,
      // the blocks say what one frame holds: a blend sees two
      blocks:
        volumes.blocks && nextVolumes === volumes
          ? { texture: volumes.blocks, count: volumes.blockCount }
          : null,
      // a store's frame: the level it is drawn at, and the finest it will reach
      detail: frame.level === undefined ? null : { level: frame.level, finest: frame.finestLevel },
      bind({ texture, uniforms }) {
        texture(4, gl.TEXTURE_3D, volumes[kind], uniforms.u_volume);
        texture(5, gl.TEXTURE_3D, nextVolumes[kind], uniforms.u_volumeNext);
      },
    };
  },
};
