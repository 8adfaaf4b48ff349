// Counts of a frame's codes, 1..255 (0, missing, left out): the histogram behind the transfer
// function's sliders, counted by each frame source from what it decodes.

/**
 * Counts of each code 1..255 in RGBA atlas pixels (red = code; code 0 or alpha 0 is missing).
 * Returns 256 counts (index = code; index 0 stays 0).
 */
export function codeHistogram(rgba) {
  const counts = new Float64Array(256);
  for (let p = 0; p < rgba.length; p += 4) {
    const code = rgba[p];
    if (code !== 0 && rgba[p + 3] !== 0) counts[code]++;
  }
  return counts;
}

/** Counts of each code 1..255 in codes one per voxel (0, missing, left out). */
export function codeCounts(codes) {
  const counts = new Float64Array(256);
  for (const code of codes) counts[code]++;
  counts[0] = 0;
  return counts;
}
