// The volume source of a streamed frame (src/render/sources/brickSource.js): bricks of several
// levels of detail in one pool texture, found through the frame's indirection table
// (sampleBricks). A coarse brick's sample stands for as many steps as its voxels are wider than
// the grid's, so the march takes strides there: sourceStride says how many, never past the
// brick's far side.
uniform sampler3D u_volume;
uniform sampler3D u_volumeNext;
uniform highp usampler3D u_bricks;
uniform highp usampler3D u_bricksNext;
uniform float u_brickSize;
uniform vec3 u_poolSize;
// the table's bricks (the grid's finest level's) along x, y, z
uniform ivec3 u_brickCount;

// the steps a ray may take from the last sample (the coarsest level of the bricks there), the
// steps from it to the brick's far side, and the ray's step (texture coordinates)
float brickStride = 1.0;
float brickLeave = 1e9;
vec3 brickRayStep = vec3(0.0);

#include <sampleBricks>

// the sample at texture coordinates of the grid (the levels already mapped)
vec2 sourceSample(vec3 position, vec3 voxels) {
  float stride, leave;
  vec2 value = sampleBricks(u_volume, u_bricks, position, voxels, u_brickSize, u_poolSize, brickRayStep, stride, leave);
#ifdef FRAME_BLEND
  float strideNext, leaveNext;
  value = mix(value, sampleBricks(u_volumeNext, u_bricksNext, position, voxels, u_brickSize, u_poolSize, brickRayStep, strideNext, leaveNext), u_frameBlend);
  stride = min(stride, strideNext);
  leave = min(leave, leaveNext);
#endif
  brickLeave = leave;
  brickStride = stride;
#ifndef MASK_MISSING
  // the filled codes: valid wherever a brick is drawn
  value = vec2(value.x, value.x > 0.0 ? 1.0 : 0.0);
#endif
  return value;
}

void sourceRay(vec3 stepTC) {
  brickRayStep = stepTC;
#ifdef LEVELS
  // heights are not linear in the slices: the far side is found across x and y only
  brickRayStep.z = 0.0;
#endif
}

// from the stride's end (half of it past the last sample), whole steps inside its brick
float sourceStride(float advance) {
  return clamp(floor(brickLeave - 0.5 * advance + 1e-3), 1.0, brickStride);
}
