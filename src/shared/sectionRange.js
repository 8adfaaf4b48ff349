// The colour range of the sections shown: what the values they hold in the frame shown span,
// robustly, as xarray's plots do with robust=True: from the 2nd to the 98th percentile, so that a
// few extreme cells (a wall's hot air, one gust) do not wash the rest out (the cells beyond take
// the end colours). When the range crosses 0 the values are signed (a vertical wind, a
// difference of scenarios, a temperature in °C around freezing): the range is made symmetric
// about 0 and drawn with a diverging map whose white is 0, as xarray does; else viridis over it.

/** The percentiles the range spans. */
export const ROBUST_PERCENTILES = [2, 98];

/**
 * @param {Float32Array[]} arrays the sections' values (NaN missing)
 * @returns {{ range: number[], diverging: boolean, count: number }} range [low, high] ([NaN,
 *   NaN] when no value is there); diverging when it crosses 0 (then low = −high); count of values
 */
export function sectionRange(arrays) {
  const total = arrays.reduce((sum, values) => sum + values.length, 0);
  const finite = new Float32Array(total);
  let count = 0;
  for (const values of arrays)
    for (let n = 0; n < values.length; n++)
      if (Number.isFinite(values[n])) finite[count++] = values[n];
  if (count === 0) return { range: [NaN, NaN], diverging: false, count };
  const sorted = finite.subarray(0, count).sort();
  let [low, high] = ROBUST_PERCENTILES.map((p) => percentile(sorted, p));
  // a field nearly constant but for a few cells: the robust range collapses, the whole one not
  if (!(high > low)) [low, high] = [sorted[0], sorted[count - 1]];
  // a constant field: a range about its value, so that it has a colour and the bar its ticks
  if (!(high > low))
    [low, high] = [low - (Math.abs(low) / 100 || 1), high + (Math.abs(high) / 100 || 1)];
  if (low < 0 && high > 0) {
    const largest = Math.max(-low, high);
    return { range: [-largest, largest], diverging: true, count };
  }
  return { range: [low, high], diverging: false, count };
}

/** The p-th percentile of sorted values, linear between the two nearest (numpy's default). */
export function percentile(sorted, p) {
  const position = ((sorted.length - 1) * p) / 100;
  const below = Math.floor(position);
  const above = Math.min(sorted.length - 1, below + 1);
  return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
}
