// Samples a volume streamed as bricks (src/render/bricks/): the frame's indirection table
// (one texel per brick of the grid's finest level: the pool slot in rgb, the level of detail + 1
// in alpha, 128 + that for a brick that shows nothing, 0 for none) says where in the pool the
// brick about a position lies and at which level; the pool's slots hold each brick with a
// one-voxel apron of its neighbours, so a trilinear sample never reads another slot and missing
// voxels never bleed across a brick's faces. A brick of level L has voxels 2^L grid voxels wide.
//
// position: texture coordinates of the grid (0..1, the levels already mapped); grid: the grid's
// voxels; brick: the bricks' edge in voxels; poolSize: the pool's voxels; rayStep: the ray's
// step in texture coordinates. Returns the sample (as sampleFrame); in `stride` the most steps a
// ray may take from there, a coarse brick's 2^L (it is crossed in as many samples as a fine one
// of its voxels) or, through a brick that shows nothing, any; and in `leave` the steps from the
// position to the brick's far side, which a stride must not pass (so the next brick is sampled
// from its face on the steps a whole texture would take).
vec2 sampleBricks(sampler3D pool, highp usampler3D table, vec3 position, vec3 grid, float brick,
                  vec3 poolSize, vec3 rayStep, out float stride, out float leave) {
  vec3 voxel = position * grid;
  ivec3 cell = clamp(ivec3(floor(voxel / brick)), ivec3(0), u_brickCount - 1);
  uvec4 entry = texelFetch(table, cell, 0);
  uint level = entry.a & 127u;
  float scale = level == 0u ? 1.0 : exp2(float(level - 1u));
  stride = entry.a >= 128u ? 1e9 : scale;
  leave = 1e9;
  // a full-resolution brick is crossed a step at a time: its far side does not matter
  if (stride > 1.0) {
    // the steps to the far side of the brick drawn here (of its level: 2^L of the grid's bricks)
    vec3 low = floor(vec3(cell) / scale) * scale * brick;
    vec3 far = (low + step(0.0, rayStep) * scale * brick) / grid;
    vec3 along = (far - position) / rayStep;
    for (int axis = 0; axis < 3; axis++)
      if (abs(rayStep[axis]) > 1e-12) leave = min(leave, along[axis]);
  }
  if (entry.a == 0u || entry.a >= 128u) return vec2(0.0);
  // the position in the level's voxels, from the corner of its brick
  vec3 local = voxel / scale - floor(vec3(cell) / scale) * brick;
  vec3 slot = vec3(entry.rgb) * (brick + 2.0);
  vec3 inSlot = clamp(local + 1.0, vec3(0.5), vec3(brick + 1.5));
  return textureLod(pool, (slot + inSlot) / poolSize, 0.0).rg;
}
