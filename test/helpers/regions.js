// Named regions of a screenshot (a PNG: { width, height, data }), for assertions on where a
// render shows what: a region is [x0, y0, x1, y1] in pixels, x1 and y1 excluded.

/** The share (0..1) of the region's pixels whose [r, g, b] passes `test`. */
export function regionShare(png, [x0, y0, x1, y1], test) {
  let passing = 0;
  for (let y = y0; y < y1; y++)
    for (let x = x0; x < x1; x++) {
      const p = 4 * (y * png.width + x);
      if (test([png.data[p], png.data[p + 1], png.data[p + 2]])) passing++;
    }
  return passing / ((x1 - x0) * (y1 - y0));
}

/** The region's mean [r, g, b]. */
export function regionMean(png, [x0, y0, x1, y1]) {
  const sum = [0, 0, 0];
  for (let y = y0; y < y1; y++)
    for (let x = x0; x < x1; x++)
      for (let c = 0; c < 3; c++) sum[c] += png.data[4 * (y * png.width + x) + c];
  return sum.map((value) => value / ((x1 - x0) * (y1 - y0)));
}
