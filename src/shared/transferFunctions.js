// Transfer function tables: 256 RGBA entries (bytes), indexed by code, alpha = opacity per voxel.

/** A 256 × 1 ramp: grey and opacity equal to the value (the X3D default). */
export function rampTable() {
  const table = new Uint8Array(1024);
  for (let n = 0; n < 256; n++) table.set([n, n, n, n], 4 * n);
  return table;
}

/**
 * The bench transfer function of ../shared/bench/peers (the same as the vtk.js peer draws):
 * code 0 transparent; over the window [low, high] of codes colour runs blue → green → red and
 * opacity rises linearly from 0 to maxOpacity; below the window blue and transparent, above it
 * red at maxOpacity.
 */
export function benchTransferFunction(low = 1, high = 255, maxOpacity = 0.05) {
  const table = new Uint8Array(1024);
  const mid = (low + high) / 2;
  for (let code = 1; code < 256; code++) {
    let rgb;
    let alpha;
    if (code <= low) [rgb, alpha] = [[0, 0, 1], 0];
    else if (code >= high) [rgb, alpha] = [[1, 0, 0], maxOpacity];
    else {
      const f = (code - low) / (high - low);
      rgb =
        code < mid
          ? [0, (code - low) / (mid - low), 1 - (code - low) / (mid - low)]
          : [(code - mid) / (high - mid), 1 - (code - mid) / (high - mid), 0];
      alpha = f * maxOpacity;
    }
    table.set([...rgb.map((c) => Math.round(c * 255)), Math.round(alpha * 255)], 4 * code);
  }
  return table;
}

/**
 * A transfer function ready for the ray caster: each entry's colour brightened by lightFactor
 * (clamped to 1), its opacity per voxel scaled by opacityFactor and corrected to one step of
 * stepVoxels (1 − (1 − a)^step), and the colour premultiplied by that opacity. Compositing a step
 * is then one multiply-add, with no pow per sample. table: N RGBA entries (bytes, alpha =
 * opacity per voxel). Returns N × 4 floats.
 *
 * With `x3dom` ({ opacityFactor, lightFactor }, the markup's fields as x3dom 1.8.3 means them)
 * the entries are instead x3dom's samples: opacity a · opacityFactor / 85 (its opacity of one of
 * its 85 steps, each √2/85 of the box's texture space long), colour · lightFactor, neither
 * premultiplied nor step-corrected; the opacity-map shader corrects them to its own step along
 * each ray (shaders/styles/opacityMap.glsl). Canyon's factors still apply first. `unclassified`:
 * the table's own colour and opacity (0..1), for styles that show one sample (MPRVolumeStyle).
 */
export function classifiedTable(
  table,
  { opacityFactor = 1, lightFactor = 1, stepVoxels = 1, x3dom = null, unclassified = false },
) {
  const classified = new Float32Array(table.length);
  if (unclassified) {
    for (let n = 0; n < table.length; n++) classified[n] = table[n] / 255;
    return classified;
  }
  for (let n = 0; n < table.length; n += 4) {
    const opacity = Math.min(1, Math.max(0, (table[n + 3] / 255) * opacityFactor));
    const light = (c) => Math.min(1, (table[n + c] / 255) * lightFactor);
    if (x3dom) {
      for (let c = 0; c < 3; c++) classified[n + c] = light(c) * x3dom.lightFactor;
      classified[n + 3] = Math.min(1, (opacity * x3dom.opacityFactor) / X3DOM_STEPS);
      continue;
    }
    const alpha = opacity >= 1 ? 1 : 1 - Math.pow(1 - opacity, stepVoxels);
    for (let c = 0; c < 3; c++) classified[n + c] = light(c) * alpha;
    classified[n + 3] = alpha;
  }
  return classified;
}

/** x3dom 1.8.3's ray: 85 steps (its constant Steps), each √2/85 of the box's texture space. */
export const X3DOM_STEPS = 85;
export const X3DOM_STEP_LENGTH = Math.SQRT2 / X3DOM_STEPS;

/**
 * A table (N entries × 4 floats) resampled to N × factor entries for nearest-entry lookups, which
 * are much cheaper per sample than linear filtering (on SwiftShader the table read was the
 * largest cost of a step): entry j holds the linear interpolation of the table at texture
 * coordinate (j + 0.5) / (N · factor), as a linear-filtered read there would return. With an odd
 * factor the centres of the original entries are resampled exactly.
 */
export function resampledTable(table, factor) {
  if (!Number.isInteger(factor) || factor < 1 || factor % 2 === 0)
    throw new RangeError('the resampling factor is an odd whole number');
  const entries = table.length / 4;
  const resampled = new Float32Array(table.length * factor);
  for (let j = 0; j < entries * factor; j++) {
    const at = Math.min(entries - 1, Math.max(0, (j + 0.5) / factor - 0.5));
    const below = Math.floor(at);
    const above = Math.min(entries - 1, below + 1);
    const weight = at - below;
    for (let c = 0; c < 4; c++)
      resampled[4 * j + c] = table[4 * below + c] * (1 - weight) + table[4 * above + c] * weight;
  }
  return resampled;
}

/** The largest odd factor that keeps a table of `entries` within `limit` entries (at least 1). */
export function resamplingFactor(entries, limit) {
  const factor = Math.max(1, Math.floor(limit / entries));
  return factor % 2 === 0 ? factor - 1 : factor;
}

/**
 * Maps a normalised code (0..1, as the atlas texture returns it) to a position in a table of
 * `entries` stretched over the window [low, high] of codes (0..255), in entries: the window's ends
 * at the centres of the first and last entries (0.5 and entries − 0.5), so code c of a 256-entry
 * table over the full window falls at the centre of entry c. For the table resampled by `factor`
 * (resampledTable) the position is in its entries. Returns { scale, offset, min, max }:
 * position = clamp(v·scale + offset, min, max); the entry read is its whole part.
 */
export function codeToTableEntry(low, high, entries, factor = 1) {
  const width = Math.max(high - low, 1e-6);
  return {
    scale: ((255 * (entries - 1)) / width) * factor,
    offset: ((-low / width) * (entries - 1) + 0.5) * factor,
    min: 0.5 * factor,
    max: (entries - 0.5) * factor,
  };
}

/**
 * The codes (normalised, 0..1) a classified, resampled table shows at all: [low, high], or null
 * when it shows none. Conservative: one table entry and a code of margin either way, and the
 * clamped ends run to 0 or 1. The ray caster skips blocks of voxels whose codes lie outside it.
 * @param {Float32Array} values the resampled table (RGBA per entry, alpha the opacity of a step)
 * @param {object} toEntry codeToTableEntry() of the window, entries and factor
 */
export function visibleCodeRange(values, toEntry) {
  let first = Infinity;
  let last = -Infinity;
  for (let e = 0; e < values.length / 4; e++)
    if (values[4 * e + 3] > 0) {
      first = Math.min(first, e);
      last = Math.max(last, e);
    }
  if (first > last) return null;
  const code = (entry) => (entry - toEntry.offset) / toEntry.scale;
  const margin = 1 / 255;
  const low = first <= Math.floor(toEntry.min) + 1 ? 0 : code(first - 1) - margin;
  const high = last >= Math.floor(toEntry.max) - 1 ? 1 : code(last + 2) + margin;
  return [Math.max(0, low), Math.min(1, high)];
}
