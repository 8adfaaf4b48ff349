// Front-to-back compositing with premultiplied alpha. step: premultiplied colour and opacity of
// one step of the classified table's length.
vec4 compositeFrontToBack(vec4 accumulated, vec4 step) {
  return accumulated + (1.0 - accumulated.a) * step;
}

// A classified step shortened to `fraction` of the table's step (the last, partial step of a
// ray): opacity 1 − (1 − a)^fraction, colour scaled with it, so results do not depend on the
// sample distance.
vec4 partialStep(vec4 step, float fraction) {
  if (step.a <= 0.0) return vec4(0.0);
  float alpha = step.a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - step.a, fraction);
  return step * (alpha / step.a);
}
