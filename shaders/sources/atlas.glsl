// The volume source of a 2D atlas (src/render/sources/atlasSource.js): a frame's slices tiled in
// one RG8 texture (code, validity), two bilinear fetches a sample. Always validity-weighted
// (MASK_MISSING): a 2D atlas has no filled copy of its codes.
uniform sampler2D u_atlas;
uniform sampler2D u_atlasNext;
uniform vec2 u_atlasSize;

#include <sampleAtlas>

// the sample at texture coordinates of the grid (the levels already mapped)
vec2 sourceSample(vec3 position, vec3 voxels) {
  vec3 voxel = position * voxels;
  vec2 value = sampleAtlas(u_atlas, voxel, u_tilePixels, u_atlasSlices, u_atlasSize);
#ifdef FRAME_BLEND
  value = mix(value, sampleAtlas(u_atlasNext, voxel, u_tilePixels, u_atlasSlices, u_atlasSize), u_frameBlend);
#endif
  return value;
}

void sourceRay(vec3 stepTC) {}

// every sample stands for one step
float sourceStride(float advance) {
  return 1.0;
}
