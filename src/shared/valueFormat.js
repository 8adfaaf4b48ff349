// A measured value as text, to the precision the data has, so a readout never claims digits the
// data lacks nor drops digits it holds. An exact float32 value (a dataset's `values`) has about 7
// significant decimal digits: it is written with 7, trailing zeros dropped (277.1 not 277.1000,
// and not the 277.10000610351562 its float64 copy would print). A value decoded from an 8-bit code
// is known only to one code step (the quantum, (high − low) / 254: 301.11105983463796 K stands
// for "301.111 K, ± half a 0.0235 K step"): it is written with one digit below the step's first,
// so two neighbouring codes read differently and each within a twentieth of a step of its value.
// The probe's text, its CSV and its NetCDF print every value through here.
import { quantisationError } from './valueEncoding.js';

/** Significant decimal digits of a float32 (24 bits of mantissa: 7.2 digits). */
export const FLOAT32_DIGITS = 7;

/**
 * The quantum of values decoded from a scalar's codes: one code's step over `range`.
 * @param {[number, number]} range
 * @returns {number}
 */
export function codeQuantum(range) {
  return 2 * quantisationError(range);
}

/**
 * The decimals that print values of a step: one digit below the step's first (0.0235 → 3,
 * 0.5 → 2, 4 → 1, 40 → 0; none for a constant field's step of 0).
 * @param {number} step
 */
export function decimalsFor(step) {
  if (!(step > 0) || !Number.isFinite(step)) return 0;
  return Math.max(0, 1 - Math.floor(Math.log10(step)));
}

/**
 * @param {number} value the value (NaN or ±Infinity: missing)
 * @param {number | null} [quantum] the step between two values the data can hold (a code's
 *   step), or null (or 0) for an exact float32 value
 * @param {string} [missing] the text of a missing value ('' in a CSV, which readers take as
 *   missing)
 * @returns {string} e.g. "278.1234" (exact), "278.010" (quantum 0.012), "missing"
 */
export function formatMeasured(value, quantum = null, missing = 'missing') {
  if (!Number.isFinite(value)) return missing;
  const text =
    quantum !== null && quantum > 0 && Number.isFinite(quantum)
      ? value.toFixed(Math.min(20, decimalsFor(quantum)))
      : trimmed(value.toPrecision(FLOAT32_DIGITS));
  // (no '-0': a value that rounds to zero is zero)
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

/** A toPrecision text without the trailing zeros of its fraction ("1.500000e-7" → "1.5e-7"). */
function trimmed(text) {
  const [mantissa, exponent] = text.split('e');
  const short = mantissa.includes('.') ? mantissa.replace(/\.?0+$/, '') : mantissa;
  return exponent === undefined ? short : `${short}e${exponent}`;
}
