// Front-to-back compositing with premultiplied alpha. voxelColour: straight colour and opacity per
// voxel length; stepVoxels: the length of this step in voxels (opacity correction makes the
// result independent of the sample distance).
vec4 compositeFrontToBack(vec4 accumulated, vec4 voxelColour, float stepVoxels) {
  float alpha = 1.0 - pow(1.0 - voxelColour.a, stepVoxels);
  float weight = (1.0 - accumulated.a) * alpha;
  return vec4(accumulated.rgb + weight * voxelColour.rgb, accumulated.a + weight);
}
