// The ray of the sample styles (opacity maps, blends, compositions): each sample's colour
// (sampleColour, made from the volume's styles) composited front to back with premultiplied
// alpha; the ray stops once nearly opaque.
#include <composite>

struct RayState {
  vec4 colour;
};

RayState styleBegin() {
  return RayState(vec4(0.0));
}

bool styleDone(RayState state) {
  return state.colour.a >= 0.99;
}

void styleSample(inout RayState state, Sample s) {
  state.colour = compositeFrontToBack(state.colour, sampleColour(s));
}

void styleSampleLast(inout RayState state, Sample s, float fraction) {
  state.colour = compositeFrontToBack(state.colour, partialStep(sampleColour(s), fraction));
}

vec4 styleEnd(RayState state) {
  return state.colour;
}
