// The seed paper's transfer-function model: 18 control points, each a colour and an opacity
// (bytes). Point 0 is fixed at code 0 and point 17 at code 255; the sixteen between are spread
// over the window-level range [low, high] (point i at the centre of the i-th sixteenth), so
// narrowing the window from [1, 254] to [64, 128] makes each cover 4 codes instead of 16. The
// 256-entry table interpolates linearly between neighbouring points and holds the first and last
// movable point out to the window's ends. Presets are the paper's own JSON
// (initTransferColors_aqm.json: {"colors": {"components": [{"id", "R", "G", "B", "A"}, …]}}) or
// Canyon's ({"format": "canyon-transfer-function", "points": [[r, g, b, a], …], "window": [lo, hi]}).

export const POINT_COUNT = 18;
export const MOVABLE_POINTS = 16;
export const DEFAULT_WINDOW = [1, 254];

// cold to warm (ColorBrewer RdYlBu, reversed), for the default points and the first function's
// tails (autoTransfer.js)
export const THERMAL = [
  [49, 54, 149],
  [69, 117, 180],
  [116, 173, 209],
  [171, 217, 233],
  [224, 243, 248],
  [255, 255, 191],
  [254, 224, 144],
  [253, 174, 97],
  [244, 109, 67],
  [215, 48, 39],
  [165, 0, 38],
];

/**
 * The editor's points before any preset: missing transparent, then cold blue to warm red with
 * opacity rising (quadratically) from clear to strong, so that warm air stands out; code 255 as the last point.
 */
export function defaultPoints() {
  return palettePoints(THERMAL, (f) => Math.round(8 + 247 * f ** 1.5));
}

// pale yellow through orange to deep magenta, for a variable drawn over another
export const PLUME = [
  [255, 247, 188],
  [254, 196, 79],
  [236, 112, 20],
  [204, 40, 110],
  [122, 1, 119],
];

/**
 * The points of a second variable drawn over the first (a pollutant over the temperature): its
 * lower half clear, so only its high values stand out as an envelope, in colours the thermal
 * default does not use.
 */
export function overlayPoints() {
  return palettePoints(PLUME, (f) => (f < 0.5 ? 0 : Math.round(255 * ((f - 0.5) / 0.5) ** 1.5)));
}

/**
 * 18 points: missing transparent, the sixteen movable ones through a palette (linear between its
 * colours) with opacity(f) over f = 0..1 across them, and code 255 as the last movable one.
 */
function palettePoints(palette, opacity) {
  const points = [[0, 0, 0, 0]];
  for (let i = 0; i < MOVABLE_POINTS; i++) {
    const f = i / (MOVABLE_POINTS - 1);
    const x = f * (palette.length - 1);
    const n = Math.min(palette.length - 2, Math.floor(x));
    const colour = palette[n].map((v, c) => Math.round(v + (x - n) * (palette[n + 1][c] - v)));
    points.push([...colour, opacity(f)]);
  }
  points.push([...points[MOVABLE_POINTS]]);
  return points;
}

/** The codes (0..255, fractional) of the 18 points for a window [low, high]. */
export function pointCodes([low, high] = DEFAULT_WINDOW) {
  const width = (high - low) / MOVABLE_POINTS;
  const codes = [0];
  for (let i = 0; i < MOVABLE_POINTS; i++) codes.push(low + (i + 0.5) * width);
  codes.push(255);
  return codes;
}

/** The 256 × RGBA table (bytes) of 18 points [r, g, b, a] over a window. */
export function tableFromPoints(points, window = DEFAULT_WINDOW) {
  checkPoints(points, 'points');
  checkWindow(window, 'window');
  const codes = pointCodes(window);
  const table = new Uint8Array(1024);
  table.set(points[0], 0);
  table.set(points[POINT_COUNT - 1], 4 * 255);
  const [first, last] = [1, MOVABLE_POINTS];
  for (let code = 1; code < 255; code++) {
    let colour;
    if (code <= codes[first]) colour = points[first];
    else if (code >= codes[last]) colour = points[last];
    else {
      let n = first;
      while (codes[n + 1] < code) n++;
      const f = (code - codes[n]) / (codes[n + 1] - codes[n]);
      colour = points[n].map((value, c) => value + f * (points[n + 1][c] - value));
    }
    table.set(
      colour.map((value) => Math.round(value)),
      4 * code,
    );
  }
  return table;
}

/**
 * A preset from its parsed JSON (either format) as { points, window } (window null when the
 * preset has none). `source` names the file in messages.
 */
export function parsePreset(json, source = 'preset') {
  if (json?.format === 'canyon-transfer-function') {
    checkPoints(json.points, `${source}: points`);
    if (json.window !== undefined && json.window !== null)
      checkWindow(json.window, `${source}: window`);
    return { points: json.points.map((point) => [...point]), window: json.window ?? null };
  }
  const components = json?.colors?.components;
  if (!Array.isArray(components))
    throw new Error(
      `${source}: not a transfer function preset (expected "colors.components", as initTransferColors_aqm.json, or "format": "canyon-transfer-function")`,
    );
  if (components.length !== POINT_COUNT)
    throw new Error(
      `${source}: colors.components has ${components.length} points; the editor has ${POINT_COUNT}`,
    );
  const points = components.map((component, n) =>
    ['R', 'G', 'B', 'A'].map((channel) => {
      const value = Number(component?.[channel]);
      if (!Number.isFinite(value) || value < 0 || value > 255)
        throw new Error(
          `${source}: colors.components[${n}].${channel} is ${JSON.stringify(component?.[channel])}; give a number 0..255`,
        );
      return value;
    }),
  );
  return { points, window: null };
}

/** A preset in Canyon's format, for saving. */
export function presetJson(points, window) {
  checkPoints(points, 'points');
  checkWindow(window, 'window');
  return {
    format: 'canyon-transfer-function',
    version: 1,
    points: points.map((point) => point.map((value) => Math.round(value))),
    window: [...window],
  };
}

function checkPoints(points, name) {
  if (!Array.isArray(points) || points.length !== POINT_COUNT)
    throw new Error(`${name}: give ${POINT_COUNT} points [r, g, b, a]`);
  points.forEach((point, n) => {
    if (
      !Array.isArray(point) ||
      point.length !== 4 ||
      point.some((value) => !Number.isFinite(value) || value < 0 || value > 255)
    )
      throw new Error(`${name}[${n}] is ${JSON.stringify(point)}; give [r, g, b, a], each 0..255`);
  });
}

function checkWindow(window, name) {
  if (
    !Array.isArray(window) ||
    window.length !== 2 ||
    !window.every(Number.isFinite) ||
    window[0] < 0 ||
    window[1] > 255 ||
    window[1] <= window[0]
  )
    throw new Error(
      `${name} is ${JSON.stringify(window)}; give [low, high] codes, 0 ≤ low < high ≤ 255`,
    );
}
