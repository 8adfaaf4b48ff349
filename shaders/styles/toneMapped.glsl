// ToneMappedVolumeStyle (Gooch shading): each sample's colour from cool to warm as its surface
// turns toward the first light (the headlight when the scene has none): t = (1 + n·L) / 2,
// colour = t · warm + (1 − t) · cool, with the sample's opacity. Names starting STYLE_ are the
// instance's own.
#include <styles/lights>
uniform vec3 STYLE_cool;
uniform vec3 STYLE_warm;

vec4 STYLE_apply(vec4 colour, Sample s) {
  if (colour.a <= 0.0) return colour;
  vec4 gradient = gradientAt(s.position);
  vec3 view = -s.direction;
  vec3 normal = dot(gradient.xyz, view) < 0.0 ? -gradient.xyz : gradient.xyz;
  vec3 light;
  vec3 toward = u_lightCount > 0 ? lightToward(0, modelPoint(s.position), light) : view;
  float t = 0.5 * (1.0 + dot(normal, toward));
  return vec4(mix(STYLE_cool, STYLE_warm, t) * colour.a, colour.a);
}
