// ShadedVolumeStyle: with lighting on, each sample lit by the scene's lights (Blinn-Phong on the
// codes' gradient, two-sided): its own colour (or the material's diffuse colour) as the diffuse
// reflectance, an ambient share of it, the material's specular and emissive colours. Samples in
// flat regions (no gradient to light) keep their colour, fading into the lit one as the gradient
// grows, so smooth air is not blackened. Names starting STYLE_ are the instance's own.
#include <styles/lights>
uniform bool STYLE_lighting;
uniform bool STYLE_material;
uniform vec3 STYLE_diffuse;
uniform vec3 STYLE_specular;
uniform vec3 STYLE_emissive;
uniform float STYLE_ambient;
uniform float STYLE_shininess;

vec4 STYLE_apply(vec4 colour, Sample s) {
  if (!STYLE_lighting || colour.a <= 0.0) return colour;
  vec4 gradient = gradientAt(s.position);
  vec3 view = -s.direction;
  vec3 normal = dot(gradient.xyz, view) < 0.0 ? -gradient.xyz : gradient.xyz;
  vec3 base = STYLE_material ? STYLE_diffuse : colour.rgb / colour.a;
  vec3 point = modelPoint(s.position);
  vec3 lit = STYLE_emissive + STYLE_ambient * base;
  for (int n = 0; n < 4; n++) {
    if (n >= u_lightCount) break;
    vec3 light;
    vec3 toward = lightToward(n, point, light);
    lit += base * light * max(dot(normal, toward), 0.0);
    vec3 halfway = normalize(toward + view);
    lit += STYLE_specular * light * pow(max(dot(normal, halfway), 0.0), STYLE_shininess);
  }
  float surface = smoothstep(0.0, 0.01, gradient.w);
  return vec4(mix(colour.rgb, clamp(lit, 0.0, 1.0) * colour.a, surface), colour.a);
}
