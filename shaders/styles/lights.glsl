// The scene's lights as the shading styles see them (src/render/sceneLights.js puts them in the
// box's model coordinates): x3dom's DirectionalLight, PointLight, SpotLight and the headlight,
// at most four, each its colour times its intensity.
uniform int u_lightCount;
// xyz: the unit direction toward a directional light (w 0), or a light's position (w 1)
uniform vec4 u_lightVector[4];
uniform vec3 u_lightColour[4];
// a spot light's unit direction (where it shines) and the cosine of its cut-off angle; w -2 for
// lights that are no spot
uniform vec4 u_lightSpot[4];

// the unit vector from a point toward light n, and the light's colour there (0 outside a spot)
vec3 lightToward(int n, vec3 point, out vec3 colour) {
  vec4 light = u_lightVector[n];
  vec3 toward = light.w > 0.5 ? normalize(light.xyz - point) : light.xyz;
  vec4 spot = u_lightSpot[n];
  colour = u_lightColour[n] * step(spot.w, dot(-toward, spot.xyz));
  return toward;
}

// a point of the box in model coordinates, from its texture coordinates
vec3 modelPoint(vec3 position) {
  return (position - 0.5) * u_boxSizeMC;
}
