// BlendedVolumeStyle: the second volume sampled where the first is (its own atlas, the same
// box and levels, blended between its frames as the first is), classified by the style inside
// it (INNER_apply), and mixed with the colour given: clamp(colour · w1 + second · w2), each
// weight a constant or one of the two opacities (src/render/styles/blended.js numbers them).
// Names starting STYLE_ are the instance's own.
#include <sampleAtlas>
uniform sampler2D STYLE_atlas;
uniform sampler2D STYLE_atlasNext;
uniform float STYLE_frameBlend;
uniform vec2 STYLE_tilePixels;
uniform vec3 STYLE_atlasSlices;
uniform vec2 STYLE_atlasSize;
uniform vec2 STYLE_weightConstants;
uniform ivec2 STYLE_weightFunctions;

vec2 STYLE_value(vec3 position) {
  vec3 voxel = volumeCoordinate(position) * vec3(STYLE_tilePixels, STYLE_atlasSlices.z);
  vec2 value = sampleAtlas(STYLE_atlas, voxel, STYLE_tilePixels, STYLE_atlasSlices, STYLE_atlasSize);
  vec2 next = sampleAtlas(STYLE_atlasNext, voxel, STYLE_tilePixels, STYLE_atlasSlices, STYLE_atlasSize);
  return mix(value, next, STYLE_frameBlend);
}

// CONSTANT, ALPHA0, ALPHA1, ONE_MINUS_ALPHA0, ONE_MINUS_ALPHA1
float STYLE_weight(int function, float constant, float alpha0, float alpha1) {
  if (function == 1) return alpha0;
  if (function == 2) return alpha1;
  if (function == 3) return 1.0 - alpha0;
  if (function == 4) return 1.0 - alpha1;
  return constant;
}

vec4 STYLE_apply(vec4 colour, Sample s) {
  Sample other = Sample(STYLE_value(s.position), s.position, s.direction);
  vec4 second = INNER_apply(INNER_INITIAL, other);
  float w1 = STYLE_weight(STYLE_weightFunctions.x, STYLE_weightConstants.x, colour.a, second.a);
  float w2 = STYLE_weight(STYLE_weightFunctions.y, STYLE_weightConstants.y, colour.a, second.a);
  return clamp(colour * w1 + second * w2, 0.0, 1.0);
}
