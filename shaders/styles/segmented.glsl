// SegmentedVolumeData: each sample takes the style of its voxel's segment (the nearest voxel of
// the identifiers atlas, never blended between segments), or nothing where that segment is
// switched off; segments without a style keep the colour given (the X3D default).
// STYLE_segmentColour is made by src/render/styles/segmented.js. Names starting STYLE_ are the
// instance's own.
uniform sampler2D STYLE_segments;
uniform vec2 STYLE_tilePixels;
uniform vec3 STYLE_atlasSlices;
// one bit per segment 0…255: set where it is switched off
uniform uint STYLE_disabled[8];

int STYLE_segment(vec3 position) {
  vec3 size = vec3(STYLE_tilePixels, STYLE_atlasSlices.z);
  vec3 voxel = clamp(floor(volumeCoordinate(position) * size), vec3(0.0), size - 1.0);
  float row = floor(voxel.z / STYLE_atlasSlices.x);
  float column = voxel.z - row * STYLE_atlasSlices.x;
  ivec2 pixel = ivec2(vec2(column, row) * STYLE_tilePixels + voxel.xy);
  return int(texelFetch(STYLE_segments, pixel, 0).r * 255.0 + 0.5);
}

vec4 STYLE_apply(vec4 colour, Sample s) {
  int segment = STYLE_segment(s.position);
  if (((STYLE_disabled[segment / 32] >> uint(segment % 32)) & 1u) == 1u) return vec4(0.0);
  return STYLE_segmentColour(segment, colour, s);
}
