// Samples a volume stored as a 2D atlas of slices (X3DOM's ImageTextureAtlas slices: slice k in
// tile column k % slicesOverX, row floor(k / slicesOverX) from the top; inside a tile voxel x runs
// right, y down). The texture holds the code in red and validity (1, or 0 for missing) in green.
// Bilinear inside a slice, linear between the two nearest slices, clamped at the bottom and top
// slices (no blending with a slice that does not exist), half-texel insets so tiles never bleed
// into their neighbours; tiles may be a fractional number of pixels wide.
//
// voxel: continuous voxel coordinates, voxel (i, j, k) spanning [i, i + 1] × [j, j + 1] × [k, k + 1]
// tile: tile size in pixels (= voxels per slice row and column); slices: slicesOverX, slicesOverY,
// numberOfSlices; atlasSize: the image in pixels. Returns (code-weighted sum, validity): divide
// the first by the second for the value of the valid neighbours only.
vec2 sampleSlice(sampler2D atlas, vec2 voxelXY, float slice, vec2 tile, vec3 slices, vec2 atlasSize) {
  float row = floor(slice / slices.x);
  float column = slice - row * slices.x;
  vec2 inside = clamp(voxelXY, vec2(0.5), tile - 0.5);
  vec2 pixel = vec2(column, row) * tile + inside;
  return texture(atlas, pixel / atlasSize).rg;
}

vec2 sampleAtlas(sampler2D atlas, vec3 voxel, vec2 tile, vec3 slices, vec2 atlasSize) {
  float position = voxel.z - 0.5;
  float lower = clamp(floor(position), 0.0, slices.z - 1.0);
  float upper = min(lower + 1.0, slices.z - 1.0);
  float weight = clamp(position - lower, 0.0, 1.0);
  vec2 a = sampleSlice(atlas, voxel.xy, lower, tile, slices, atlasSize);
  vec2 b = sampleSlice(atlas, voxel.xy, upper, tile, slices, atlasSize);
  return mix(a, b, weight);
}
