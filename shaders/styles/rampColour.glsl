// The colour a sample has before any style classifies it (the X3D default, an opacity map
// without a transfer function): grey and opacity per voxel equal to the code (0..1), as one
// premultiplied step of the sample distance; nothing where the voxel is missing.
vec4 rampColour(Sample s) {
  float code = s.value.x / max(s.value.y, 0.01);
  float alpha = 1.0 - pow(max(1.0 - code, 0.0), u_sampleDistanceVoxels);
  return vec4(vec3(code * alpha), alpha) * step(0.5, s.value.y);
}
