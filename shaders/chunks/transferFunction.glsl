// Colour of a code through a classified transfer function table (premultiplied colour and the
// opacity of one step, as classifiedTable() in src/shared/transferFunctions.js makes it, resampled
// finely enough by resampledTable() to be read at the nearest entry: no filtering per sample).
// code: normalised (0..1); toTexture: (scale, offset, min, max) from codeToTableEntry(), divided
// by the table's width, which stretches the window of codes over the table in texture
// coordinates. The table is NEAREST-filtered: a textureLod costs less than a texelFetch on
// SwiftShader and reads the same entry.
vec4 classify(sampler2D table, float code, vec4 toTexture) {
  float u = clamp(code * toTexture.x + toTexture.y, toTexture.z, toTexture.w);
  return textureLod(table, vec2(u, 0.5), 0.0);
}
