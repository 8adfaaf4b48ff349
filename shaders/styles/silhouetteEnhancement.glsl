// SilhouetteEnhancementVolumeStyle: opacity kept (retained) and added where the surface is seen
// edge-on (boundary), sharper with the exponent: O = O · (retained + boundary · (1 − |n·V|)^sharpness).
// Names starting STYLE_ are the instance's own.
uniform float STYLE_retained;
uniform float STYLE_boundary;
uniform float STYLE_sharpness;

vec4 STYLE_apply(vec4 colour, Sample s) {
  if (colour.a <= 0.0) return colour;
  vec4 gradient = gradientAt(s.position);
  if (gradient.w < 1e-4) return colour;
  float edgeOn = 1.0 - abs(dot(gradient.xyz, s.direction));
  float opacity = min(1.0, colour.a * (STYLE_retained + STYLE_boundary * pow(edgeOn, STYLE_sharpness)));
  return colour * (opacity / colour.a);
}
