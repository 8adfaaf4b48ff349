// Colour of a code through a classified transfer function table (premultiplied colour and the
// opacity of one step, as classifiedTable() in src/shared/transferFunctions.js makes it, resampled
// finely enough by resampledTable() to be read at the nearest entry: no filtering per sample).
// code: normalised (0..1); toEntry: (scale, offset, min, max) from codeToTableEntry(), which
// stretches the window of codes over the table.
vec4 classify(sampler2D table, float code, vec4 toEntry) {
  float entry = clamp(code * toEntry.x + toEntry.y, toEntry.z, toEntry.w);
  return texelFetch(table, ivec2(entry, 0), 0);
}
