// The histogram of a frame's codes (missing voxels left out), drawn behind the transfer-function
// sliders over the window they span.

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

/** Draws log-scaled bars of the codes in [low, high] across a canvas. */
export function drawHistogram(canvas, counts, [low, high]) {
  const context = canvas.getContext('2d');
  const { width, height } = canvas;
  context.clearRect(0, 0, width, height);
  if (!counts) return;
  const first = Math.max(1, Math.floor(low));
  const last = Math.min(255, Math.ceil(high));
  let peak = 0;
  for (let code = first; code <= last; code++) peak = Math.max(peak, counts[code]);
  if (peak === 0) return;
  const top = Math.log1p(peak);
  context.fillStyle = 'rgba(160, 180, 200, 0.35)';
  const barWidth = width / Math.max(1, high - low);
  for (let code = first; code <= last; code++) {
    if (!counts[code]) continue;
    const bar = (Math.log1p(counts[code]) / top) * height;
    const x = ((code - 0.5 - low) / (high - low)) * width;
    context.fillRect(x, height - bar, Math.max(1, barWidth), bar);
  }
}
