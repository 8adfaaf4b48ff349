// OpacityMapVolumeStyle: each sample's code through the classified transfer function table
// (premultiplied colour and the opacity of one step); the colour it is given is replaced.
// Names starting STYLE_ are the instance's own (src/render/styles/styleProgram.js).
#include <transferFunction>
uniform sampler2D STYLE_transferFunction;
uniform vec4 STYLE_toEntry;
// x3dom's steps per unit of texture space when the markup gave x3dom's factors, else 0
uniform float STYLE_x3domSteps;

// An entry of x3dom's samples (colour, and the opacity of one x3dom step) as this ray's step:
// the step's length in texture space (along the ray, whatever the grid's shape) over x3dom's
// makes 1 − (1 − a)^n, so the markup's factors draw as under x3dom, at any sample distance.
vec4 STYLE_x3domStep(vec4 entry, vec3 direction) {
  vec3 perModel = direction / u_boxSizeMC;
  vec3 voxels = vec3(u_tilePixels, u_atlasSlices.z);
  float steps = u_sampleDistanceVoxels * length(perModel) / length(perModel * voxels);
  float alpha = 1.0 - pow(max(1.0 - entry.a, 0.0), steps * STYLE_x3domSteps);
  return vec4(entry.rgb * alpha, alpha);
}

// the table's colour of the valid neighbours' mean code, or nothing where fewer than half of
// the neighbours are valid (a missing, building voxel); without branches, which cost more per
// sample than the table read they would save (the one on x3dom's factors is the same for all)
vec4 STYLE_apply(vec4 colour, Sample s) {
  vec4 classified = classify(STYLE_transferFunction, s.value.x / max(s.value.y, 0.01), STYLE_toEntry);
  if (STYLE_x3domSteps > 0.0) classified = STYLE_x3domStep(classified, s.direction);
  return classified * step(0.5, s.value.y);
}
