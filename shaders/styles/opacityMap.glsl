// OpacityMapVolumeStyle: each sample's code through the classified transfer function table,
// composited front to back with premultiplied alpha; the ray stops once nearly opaque.
// A style chunk provides RayState, styleBegin, styleDone, styleSample (a whole step),
// styleSampleLast (the partial last step) and styleEnd; volume.frag.glsl marches the ray.
uniform sampler2D u_transferFunction;
uniform vec4 u_toEntry;

struct RayState {
  vec4 colour;
};

RayState styleBegin() {
  return RayState(vec4(0.0));
}

bool styleDone(RayState state) {
  return state.colour.a >= 0.99;
}

// the table's colour of the valid neighbours' mean code, or nothing where fewer than half of
// the neighbours are valid (a missing, building voxel); without branches, which cost more per
// sample than the table read they would save
vec4 classified(vec2 value) {
  vec4 colour = classify(u_transferFunction, value.x / max(value.y, 0.01), u_toEntry);
  return colour * step(0.5, value.y);
}

void styleSample(inout RayState state, vec2 value) {
  state.colour = compositeFrontToBack(state.colour, classified(value));
}

void styleSampleLast(inout RayState state, vec2 value, float fraction) {
  state.colour = compositeFrontToBack(state.colour, partialStep(classified(value), fraction));
}

vec4 styleEnd(RayState state) {
  return state.colour;
}
