// CartoonVolumeStyle: colour in colorSteps flat bands by how squarely the surface faces the eye,
// from orthogonalColor (seen edge-on) to parallelColor (seen face-on), with the sample's opacity.
// Names starting STYLE_ are the instance's own.
uniform vec3 STYLE_orthogonal;
uniform vec3 STYLE_parallel;
uniform float STYLE_steps;

vec4 STYLE_apply(vec4 colour, Sample s) {
  if (colour.a <= 0.0) return colour;
  vec4 gradient = gradientAt(s.position);
  if (gradient.w < 1e-4) return colour;
  float facing = abs(dot(gradient.xyz, s.direction));
  float band = STYLE_steps > 1.0 ? min(floor(facing * STYLE_steps), STYLE_steps - 1.0) / (STYLE_steps - 1.0) : 1.0;
  return vec4(mix(STYLE_orthogonal, STYLE_parallel, band) * colour.a, colour.a);
}
