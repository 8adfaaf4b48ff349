// The histogram of a frame's codes (missing voxels left out; counted by its frame source,
// src/frames/), drawn behind the transfer-function sliders over the window they span.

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
