// IsoSurfaceVolumeData: the ray stops at the first surface it crosses, where the valid codes on
// either side of a step straddle one of the surface values; the crossing is refined by
// bisection, and the surface is coloured there by its style (STYLE_surfaceColour, made by
// src/render/styles/isoSurface.js), opaque. Steps touching a missing voxel cross nothing, so a
// building's face is never taken for a surface. Names starting STYLE_ are the instance's own.
uniform float STYLE_values[16];
uniform int STYLE_count;
uniform float STYLE_tolerance;

struct RayState {
  vec4 colour;
  vec2 previous;
  vec3 previousPosition;
  float found;
};

RayState styleBegin() {
  return RayState(vec4(0.0), vec2(0.0), vec3(0.0), 0.0);
}

bool styleDone(RayState state) {
  return state.found > 0.5;
}

// the point between two positions where the codes cross `value`, by bisection
vec3 STYLE_refine(vec3 low, vec3 high, float below, float value) {
  for (int i = 0; i < 6; i++) {
    vec3 middle = 0.5 * (low + high);
    float difference = codeAt(middle, value) - value;
    if (below * difference <= 0.0) high = middle;
    else {
      low = middle;
      below = difference;
    }
  }
  return 0.5 * (low + high);
}

void STYLE_add(inout RayState state, Sample s) {
  if (s.value.y >= 0.5 && state.previous.y >= 0.5) {
    float a = state.previous.x / state.previous.y;
    float b = s.value.x / s.value.y;
    for (int n = 0; n < 16; n++) {
      if (n >= STYLE_count) break;
      float value = STYLE_values[n];
      if ((a - value) * (b - value) > 0.0 || a == b) continue;
      vec3 hit = STYLE_refine(state.previousPosition, s.position, a - value, value);
      if (gradientAt(hit).w <= STYLE_tolerance) continue;
      Sample surface = Sample(sampleFrame(hit, vec3(u_tilePixels, u_atlasSlices.z)), hit, s.direction);
      vec4 colour = STYLE_surfaceColour(n, surface);
      if (colour.a <= 0.0) continue;
      state.colour = vec4(colour.rgb / colour.a, 1.0);
      state.found = 1.0;
      return;
    }
  }
  state.previous = s.value;
  state.previousPosition = s.position;
}

void styleSample(inout RayState state, Sample s) {
  STYLE_add(state, s);
}

void styleSampleLast(inout RayState state, Sample s, float fraction) {
  STYLE_add(state, s);
}

vec4 styleEnd(RayState state) {
  return state.colour;
}
