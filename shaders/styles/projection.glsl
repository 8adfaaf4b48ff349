// ProjectionVolumeStyle (X3D): the ray's maximum (PROJECTION_MAX), minimum (PROJECTION_MIN) or
// average (PROJECTION_AVERAGE) intensity over its valid samples, drawn as grey, opaque where the
// ray met any valid voxel. With MAX and an intensityThreshold > 0 the first local maximum above
// the threshold is taken (LMIP): the ray stops where the intensity falls again after passing it.
// Intensities are codes normalised to 0..1, as the atlas holds them; STYLE_colour (made by
// src/render/styles/projection.js) turns the result into grey or the inner style's colour.
uniform float STYLE_intensityThreshold;

struct RayState {
  float best;
  float sum;
  float weight;
  float found;
};

RayState styleBegin() {
#ifdef PROJECTION_MIN
  return RayState(1.0, 0.0, 0.0, 0.0);
#else
  return RayState(0.0, 0.0, 0.0, 0.0);
#endif
}

bool styleDone(RayState state) {
  return state.found > 0.5;
}

void STYLE_add(inout RayState state, vec2 value, float fraction) {
  if (value.y < 0.5) return;
  float intensity = value.x / value.y;
#if defined(PROJECTION_MIN)
  state.best = min(state.best, intensity);
#elif defined(PROJECTION_AVERAGE)
  state.sum += intensity * fraction;
#else
  if (STYLE_intensityThreshold > 0.0 && state.best > STYLE_intensityThreshold && intensity < state.best)
    state.found = 1.0;
  else
    state.best = max(state.best, intensity);
#endif
  state.weight += fraction;
}

void styleSample(inout RayState state, Sample s) {
  STYLE_add(state, s.value, 1.0);
}

void styleSampleLast(inout RayState state, Sample s, float fraction) {
  STYLE_add(state, s.value, fraction);
}

vec4 styleEnd(RayState state) {
  if (state.weight <= 0.0) return vec4(0.0);
#ifdef PROJECTION_AVERAGE
  float intensity = state.sum / state.weight;
#else
  float intensity = state.best;
#endif
  return STYLE_colour(intensity);
}
