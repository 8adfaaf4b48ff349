// Colour and opacity of a code through the transfer function: the window [low, high] of codes
// (0..255) is stretched over the whole table; the table's alpha is opacity per voxel of path.
// opacityFactor scales opacity, lightFactor brightens colour (as X3DOM's OpacityMapVolumeStyle).
// visible: the part of the table (0..1) where opacity is not zero; outside it the table is not
// read at all, which saves a texture fetch for every sample of transparent values.
vec4 classify(sampler2D transferFunction, float code, vec2 window, vec2 visible, float opacityFactor, float lightFactor) {
  float position = clamp((code - window.x) / max(window.y - window.x, 1e-6), 0.0, 1.0);
  if (position < visible.x || position > visible.y) return vec4(0.0);
  // position 0 and 1 at the centres of the first and last entries: code c of a 256-entry table
  // over the full window reads entry c exactly
  float entries = float(textureSize(transferFunction, 0).x);
  vec4 colour = texture(transferFunction, vec2((position * (entries - 1.0) + 0.5) / entries, 0.5));
  return vec4(min(colour.rgb * lightFactor, vec3(1.0)), clamp(colour.a * opacityFactor, 0.0, 1.0));
}
