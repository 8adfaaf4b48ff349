// The volume source of a whole 3D texture (src/render/sources/textureSource.js): one trilinear
// fetch a sample. With MASK_MISSING, RG8 (code, validity) for validity-weighted samples; without
// it, R8 codes whose missing voxels beside the air are filled from it, valid everywhere a ray
// goes (the opaque scene hides the missing voxels).
uniform sampler3D u_volume;
uniform sampler3D u_volumeNext;

// the sample at texture coordinates of the grid (the levels already mapped)
vec2 sourceSample(vec3 position, vec3 voxels) {
#ifdef MASK_MISSING
  vec2 value = textureLod(u_volume, position, 0.0).rg;
#ifdef FRAME_BLEND
  value = mix(value, textureLod(u_volumeNext, position, 0.0).rg, u_frameBlend);
#endif
  return value;
#else
  float code = textureLod(u_volume, position, 0.0).r;
#ifdef FRAME_BLEND
  code = mix(code, textureLod(u_volumeNext, position, 0.0).r, u_frameBlend);
#endif
  return vec2(code, 1.0);
#endif
}

void sourceRay(vec3 stepTC) {}

// every sample stands for one step
float sourceStride(float advance) {
  return 1.0;
}
