// MPRVolumeStyle: each ray shows the voxel where it first meets one of the planes (texture space:
// dot(p, normal) = position), through the transfer function, opaque with forceOpaque; nothing
// where it meets none before it leaves the box or reaches the scene's depth (a building), nor on
// a missing voxel. The samples only tell where the ray runs: the planes are met analytically.
// Names starting STYLE_ are the instance's own (src/render/styles/styleProgram.js).
uniform sampler2D STYLE_transferFunction;
uniform vec4 STYLE_toEntry;
uniform vec4 STYLE_planes[4];
uniform int STYLE_planeCount;
uniform float STYLE_forceOpaque;

struct RayState {
  vec3 begin;
  vec3 end;
  float samples;
};

RayState styleBegin() {
  return RayState(vec3(0.0), vec3(0.0), 0.0);
}

bool styleDone(RayState state) {
  return false;
}

// one step along the ray in texture coordinates, as the ray caster takes it
vec3 STYLE_step(vec3 direction) {
  vec3 perModel = direction / u_boxSizeMC;
  return perModel * (u_sampleDistanceVoxels / length(perModel * vec3(u_tilePixels, u_atlasSlices.z)));
}

// a sample's step (or the `fraction` of one) around its centre extends the ray's known part
void STYLE_extend(inout RayState state, Sample s, float fraction) {
  vec3 around = 0.5 * fraction * STYLE_step(s.direction);
  if (state.samples < 0.5) state.begin = s.position - around;
  state.end = s.position + around;
  state.samples += 1.0;
}

void styleSample(inout RayState state, Sample s) {
  STYLE_extend(state, s, 1.0);
}

void styleSampleLast(inout RayState state, Sample s, float fraction) {
  STYLE_extend(state, s, fraction);
}

vec4 styleEnd(RayState state) {
  if (state.samples < 0.5) return vec4(0.0);
  vec3 span = state.end - state.begin;
  // the nearest plane met on the ray's way, as a fraction of it
  float nearest = 2.0;
  for (int n = 0; n < 4; n++) {
    if (n >= STYLE_planeCount) break;
    vec3 normal = STYLE_planes[n].xyz;
    float across = dot(span, normal);
    if (abs(across) < 1e-6) continue;
    float at = (STYLE_planes[n].w - dot(state.begin, normal)) / across;
    if (at >= 0.0 && at <= 1.0) nearest = min(nearest, at);
  }
  if (nearest > 1.0) return vec4(0.0);
  // the ray's ends are known to half a step: a plane met beyond the box is not met
  vec3 position = state.begin + nearest * span;
  if (any(lessThan(position, vec3(0.0))) || any(greaterThan(position, vec3(1.0)))) return vec4(0.0);
  vec2 value = sampleFrame(position, vec3(u_tilePixels, u_atlasSlices.z));
  if (value.y < 0.5) return vec4(0.0);
  vec4 colour = classify(STYLE_transferFunction, value.x / value.y, STYLE_toEntry);
  float alpha = STYLE_forceOpaque > 0.5 ? 1.0 : colour.a;
  return vec4(colour.rgb * alpha, alpha);
}
