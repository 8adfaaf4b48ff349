// OpacityMapVolumeStyle: each sample's code through the classified transfer function table
// (premultiplied colour and the opacity of one step); the colour it is given is replaced.
// Names starting STYLE_ are the instance's own (src/render/styles/styleProgram.js).
#include <transferFunction>
uniform sampler2D STYLE_transferFunction;
uniform vec4 STYLE_toEntry;

// the table's colour of the valid neighbours' mean code, or nothing where fewer than half of
// the neighbours are valid (a missing, building voxel); without branches, which cost more per
// sample than the table read they would save
vec4 STYLE_apply(vec4 colour, Sample s) {
  vec4 classified = classify(STYLE_transferFunction, s.value.x / max(s.value.y, 0.01), STYLE_toEntry);
  return classified * step(0.5, s.value.y);
}
