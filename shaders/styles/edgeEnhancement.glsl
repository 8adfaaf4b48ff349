// EdgeEnhancementVolumeStyle: where the surface turns away from the eye by more than
// gradientThreshold (radians), its colour goes toward edgeColor as |n·V| falls:
// colour = mix(edgeColor, colour, |n·V|). Names starting STYLE_ are the instance's own.
uniform vec3 STYLE_edgeColour;
uniform float STYLE_cosThreshold;

vec4 STYLE_apply(vec4 colour, Sample s) {
  vec4 gradient = gradientAt(s.position);
  float facing = abs(dot(gradient.xyz, s.direction));
  if (gradient.w < 1e-4 || facing > STYLE_cosThreshold) return colour;
  return vec4(mix(STYLE_edgeColour * colour.a, colour.rgb, facing), colour.a);
}
