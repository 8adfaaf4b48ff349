// The value encoding of the dataset contract. Scalars ("uint8"): code 0 is missing, code c in
// 1..255 stands for range[0] + (c - 1) * (range[1] - range[0]) / 254. Vectors ("rgb8"): each of
// R, G, B codes one component the same way, and 0 in all three marks missing. Non-finite values
// (NaN, ±Infinity: a text "1E+999", a double beyond float32's ±3.4e38 once stored as float32)
// are missing too: no range could hold them. Shared by the converter (encode) and the viewer
// (decode, legends).

export const MISSING_CODE = 0;
export const FIRST_CODE = 1;
export const LAST_CODE = 255;
const STEPS = LAST_CODE - FIRST_CODE;

/** The physical value a code stands for (NaN for the missing code). */
export function decodeValue(code, range) {
  if (code === MISSING_CODE) return NaN;
  return range[0] + ((code - FIRST_CODE) * (range[1] - range[0])) / STEPS;
}

/** The code of a physical value, clamped into 1..255; NaN or ±Infinity (missing) gives 0. */
export function encodeValue(value, range) {
  // value - value is NaN for NaN and ±Infinity, 0 for every finite value
  if (value - value !== 0) return MISSING_CODE;
  const span = range[1] - range[0];
  const code = span > 0 ? FIRST_CODE + Math.round(((value - range[0]) * STEPS) / span) : FIRST_CODE;
  return code < FIRST_CODE ? FIRST_CODE : code > LAST_CODE ? LAST_CODE : code;
}

/** Half the value step between two codes: the largest error of an encode-decode round trip. */
export function quantisationError(range) {
  return (range[1] - range[0]) / STEPS / 2;
}

/**
 * Makes every non-finite value of `values` (a Float32Array, in place) NaN, and returns the
 * range of the rest and the counts: what a frame's reader reports, whichever format it read.
 * @returns {{ min: number, max: number, missing: number, nonFinite: number }} min > max when
 *   every value is missing
 */
export function finiteSummary(values) {
  let min = Infinity;
  let max = -Infinity;
  let missing = 0;
  let nonFinite = 0;
  for (let n = 0; n < values.length; n++) {
    const value = values[n];
    if (value - value !== 0) {
      if (value === value) {
        values[n] = NaN;
        nonFinite++;
      }
      missing++;
      continue;
    }
    if (value < min) min = value;
    if (value > max) max = value;
  }
  return { min, max, missing, nonFinite };
}

/**
 * Encodes a scalar field (NaN or ±Infinity = missing) into codes. Values outside `range` are clamped and
 * counted, so that the caller can report them.
 */
export function encodeScalarField(values, range, codes = new Uint8Array(values.length)) {
  const [low, high] = range;
  const scale = high > low ? STEPS / (high - low) : 0;
  let below = 0;
  let above = 0;
  let missing = 0;
  for (let n = 0; n < values.length; n++) {
    const value = values[n];
    if (value - value !== 0) {
      codes[n] = MISSING_CODE;
      missing++;
      continue;
    }
    if (value < low) below++;
    else if (value > high) above++;
    const code = FIRST_CODE + Math.round((value - low) * scale);
    codes[n] = code < FIRST_CODE ? FIRST_CODE : code > LAST_CODE ? LAST_CODE : code;
  }
  return { codes, below, above, missing };
}

/**
 * Encodes two or three component fields into interleaved RGB codes over one shared range. A
 * voxel where any component is missing becomes [0, 0, 0]; with two components, blue holds the
 * code of zero so that it decodes as w = 0.
 */
export function encodeVectorField(components, range, codes = null) {
  const count = components[0].length;
  codes ??= new Uint8Array(count * 3);
  const [low, high] = range;
  const scale = high > low ? STEPS / (high - low) : 0;
  const zeroCode = encodeValue(0, range);
  let below = 0;
  let above = 0;
  let missing = 0;
  const [u, v, w] = components;
  for (let n = 0, p = 0; n < count; n++, p += 3) {
    const a = u[n];
    const b = v[n];
    const c = w ? w[n] : 0;
    if (a - a !== 0 || b - b !== 0 || c - c !== 0) {
      codes[p] = codes[p + 1] = codes[p + 2] = MISSING_CODE;
      missing++;
      continue;
    }
    for (let channel = 0; channel < 3; channel++) {
      if (channel === 2 && !w) {
        codes[p + 2] = zeroCode;
        continue;
      }
      const value = channel === 0 ? a : channel === 1 ? b : c;
      if (value < low) below++;
      else if (value > high) above++;
      const code = FIRST_CODE + Math.round((value - low) * scale);
      codes[p + channel] = code < FIRST_CODE ? FIRST_CODE : code > LAST_CODE ? LAST_CODE : code;
    }
  }
  return { codes, below, above, missing };
}
