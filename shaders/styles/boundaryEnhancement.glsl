// BoundaryEnhancementVolumeStyle: opacity kept (retained) and added where the codes change
// (boundary), with the gradient's length in codes per voxel to the power opacityFactor:
// O = O · (retained + boundary · |∇f|^factor). Names starting STYLE_ are the instance's own.
uniform float STYLE_retained;
uniform float STYLE_boundary;
uniform float STYLE_factor;

vec4 STYLE_apply(vec4 colour, Sample s) {
  if (colour.a <= 0.0) return colour;
  float size = gradientAt(s.position).w;
  float opacity = min(1.0, colour.a * (STYLE_retained + STYLE_boundary * pow(size, STYLE_factor)));
  return colour * (opacity / colour.a);
}
