// Colour and opacity of a code through the transfer function: the window [low, high] of codes
// (0..255) is stretched over the whole table; the table's alpha is opacity per voxel of path.
// opacityFactor scales opacity, lightFactor brightens colour (as X3DOM's OpacityMapVolumeStyle).
vec4 classify(sampler2D transferFunction, float code, vec2 window, float opacityFactor, float lightFactor) {
  float position = clamp((code - window.x) / max(window.y - window.x, 1e-6), 0.0, 1.0);
  vec4 colour = texture(transferFunction, vec2(position, 0.5));
  return vec4(min(colour.rgb * lightFactor, vec3(1.0)), clamp(colour.a * opacityFactor, 0.0, 1.0));
}
