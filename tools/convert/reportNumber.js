// Numbers in --inspect's report with the digits the file's values carry, not the noise of their
// arithmetic: PALM writes its output times as float64 sums of float steps (300.0550000000021 s),
// WRF's mean layer thickness is a quotient (584.3747037037037 m). Rounded to a millionth of their
// scale, the trailing zeros stripped, they read 300.055 s and 584.3747 m.

/** The relative precision kept: a millionth, coarser than float32's noise, finer than any output's. */
const RELATIVE = 1e-6;

/**
 * A number as the report prints it.
 * @param {number|null|undefined} value
 * @param {{ scale?: number, finest?: number }} [options] scale: the magnitude the precision is
 *   relative to (default the value's own), the largest of a list so that 1e-13 among times of
 *   300 s reads 0; finest: a step kept however large the value (0.001 for map coordinates in
 *   metres, so that a UTM northing keeps its decimetres)
 * @returns {string} '?' for null or undefined
 */
export function reportNumber(value, { scale = 0, finest = Infinity } = {}) {
  if (value === null || value === undefined) return '?';
  if (!Number.isFinite(value)) return String(value);
  const magnitude = Math.max(Math.abs(scale), Math.abs(value));
  if (magnitude === 0) return '0';
  const exponent = Math.min(
    Math.floor(Math.log10(magnitude * RELATIVE)),
    Number.isFinite(finest) ? Math.floor(Math.log10(finest)) : Infinity,
  );
  if (exponent >= 0) {
    const step = 10 ** exponent;
    return String(Math.round(value / step) * step);
  }
  // toFixed rounds in decimal, so no new float noise comes back; Number() strips the zeros
  return String(Number(value.toFixed(Math.min(-exponent, 100))));
}

/** Map coordinates (a grid's origin, metres or degrees): to the millionth, and at least to 1 mm. */
export function reportCoordinate(value) {
  return reportNumber(value, { finest: 0.001 });
}
