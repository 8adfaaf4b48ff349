// The first transfer function of a variable nobody has tuned, chosen from its values (the code
// counts of its first frame, all of it and near the ground), so that the first picture shows the
// field's structure and the buildings through it:
// - opacity follows the values' rank, not their magnitude: only the tenth of the values on one
//   side (the tail) is drawn, and the bulk of the air is clear whatever the distribution's shape
//   (a linear ramp over the range fills a box of wind speed, whose values are spread evenly, with
//   an opaque slab, and leaves the sample's warm street air as a faint haze under the cooler air
//   over it);
// - the tail is on the side the air near the ground is on: the high values over a heated street,
//   the low ones of a stable night's ground air or of a sheltered canyon's wind;
// - the window spans the tail, so its colours tell its structure apart, and values past it (a
//   hot spot) stay opaque in the last colour;
// - a signed quantity (a range across 0: u, v, w, an anomaly, a difference A − B) gets a
//   diverging map centred on 0 with both tails opaque and 0 clear.
// ParaView and vtk.js start from a linear ramp over the range; rank-based opacity is what the
// histogram-equalised presets of medical viewers do, for the same reason.
import { MOVABLE_POINTS, pointCodes, THERMAL } from './transferPoints.js';
import { FIRST_CODE, LAST_CODE } from './valueEncoding.js';

// ColorBrewer RdBu, reversed (blue negative, red positive), white at 0
export const DIVERGING = [
  [5, 48, 97],
  [33, 102, 172],
  [67, 147, 195],
  [146, 197, 222],
  [209, 229, 240],
  [247, 247, 247],
  [253, 219, 199],
  [244, 165, 130],
  [214, 96, 77],
  [178, 24, 43],
  [103, 0, 31],
];

// the share of the values that make the tail drawn: nearly clear at its start, fully opaque
// from a third of the way in, its colours spread over it
const TAIL = 0.1;
const OPAQUE_FROM = 0.5;
// the share of the values past the window at its far end: the last colour marks its spots
const SPOTS = 0.01;
const FAINT = 1;
const STRONG = 255;

/**
 * The first function of a variable: { points, window } (the editor's 18 points and its window in
 * codes), or null when the frame has no value.
 * @param {{ all: ArrayLike<number>, near: ArrayLike<number> }} counts the 256 code counts (code 0
 *   missing) of a frame, and of its levels near the ground (among the buildings)
 * @param {{ range: [number, number] }} variable its description in dataset.json
 * @param {{ palette?: number[][] }} [options] the colours of a sequential map, from the tail's
 *   start to its extreme (default the thermal map's half on the tail's side): a second variable
 *   drawn over the first takes colours of its own
 */
export function automaticFunction({ all, near }, variable, { palette: own } = {}) {
  const cumulative = cumulativeCounts(all);
  if (cumulative[255] === 0) return null;
  // a code's rank: the share of the voxels below it plus half of its own, so that a code holding
  // a large share (a field of few codes) sits inside its tail, not past it
  const rank = (code) => {
    const c = Math.max(1, Math.min(255, Math.round(code)));
    return (cumulative[c - 1] + cumulative[c]) / 2 / cumulative[255];
  };
  const percentile = (p) => {
    let code = 1;
    while (code < 255 && cumulative[code] < p * cumulative[255]) code++;
    return code;
  };
  const [min, max] = variable.range;
  if (min < 0 && max > 0)
    return divergingFunction(
      percentile,
      FIRST_CODE + ((LAST_CODE - FIRST_CODE) * -min) / (max - min),
    );
  // the tail on the side the air near the ground is on: warm air over a heated street, the slow
  // air of a canyon, the cool ground air of a stable night (where the high tail is the air aloft)
  const high = rank(median(near ?? all)) >= 0.5;
  const from = high ? 1 - TAIL : TAIL;
  let window = high
    ? [percentile(from), percentile(1 - SPOTS)]
    : [percentile(SPOTS), percentile(from)];
  if (window[1] - window[0] < 2) window = widened(window);
  // opacity rises over the codes from the tail's start to where a third of it is in, each code
  // counted whole: a field of a few values still has its extreme one drawn
  const start = percentile(from);
  const full = percentile(high ? 1 - TAIL * (1 - OPAQUE_FROM) : TAIL * (1 - OPAQUE_FROM));
  const span = Math.abs(full - start) + 1;
  const opacity = (code) => {
    const into = (high ? code - start : start - code) + 0.5;
    const above = Math.min(1, into / span);
    return into < 0 ? 0 : Math.round(FAINT + (STRONG - FAINT) * above ** 1.5);
  };
  // the tail in the thermal map's half on its side: warm colours for the high values, cool ones
  // for the low, each as saturated as the map goes where the tail is opaque
  // (a palette of its own runs from clear to strong: its strong end at the tail's extreme)
  const palette = own
    ? high
      ? own
      : [...own].reverse()
    : high
      ? THERMAL.slice(5)
      : // (from its mid blue: the map's navy end, opaque, is near black over the dark view)
        THERMAL.slice(1, 6);
  const points = pointsOver(palette, window, opacity);
  // the bulk's side of the window holds every value past it: the bulk itself, clear (where
  // there is one: a field of one value is all tail)
  const bulk = high ? cumulative[window[0] - 1] > 0 : cumulative[255] - cumulative[window[1]] > 0;
  if (bulk) for (const n of high ? [1] : [MOVABLE_POINTS, MOVABLE_POINTS + 1]) points[n][3] = 0;
  return { points, window };
}

/** A diverging function: its window symmetric about 0's (fractional) code, opacity rising with |value|. */
function divergingFunction(percentile, zero) {
  const reach = Math.max(zero - percentile(0.01), percentile(0.99) - zero, 1);
  const window = [Math.max(1, zero - reach), Math.min(254, zero + reach)];
  // the rank of |value| is not in the histogram; its distance from 0 over the tails' is
  const low = zero - percentile(0.05);
  const high = percentile(0.95) - zero;
  const opacity = (code) => {
    const tail = code < zero ? low : high;
    const distance = Math.abs(code - zero) / Math.max(tail, 1);
    const above = Math.min(1, Math.max(0, (distance - 0.3) / 0.7));
    return Math.round(FAINT * Math.min(1, distance / 0.3) + (STRONG - FAINT) * above ** 2);
  };
  return { points: pointsOver(DIVERGING, window, opacity), window };
}

/** A window of fewer than two codes (a field of one or two values) made two wide, within 1..255. */
function widened([low, high]) {
  const from = Math.max(1, Math.min(low - 1, 253));
  return [from, Math.min(255, Math.max(high + 1, from + 2))];
}

/** The 18 points: missing clear, the sixteen through `palette` with opacity(code), the last. */
function pointsOver(palette, window, opacity) {
  const codes = pointCodes(window);
  const points = [[0, 0, 0, 0]];
  for (let i = 1; i <= MOVABLE_POINTS; i++) {
    const x = ((i - 1) / (MOVABLE_POINTS - 1)) * (palette.length - 1);
    const n = Math.min(palette.length - 2, Math.floor(x));
    const colour = palette[n].map((v, c) => Math.round(v + (x - n) * (palette[n + 1][c] - v)));
    points.push([...colour, opacity(codes[i])]);
  }
  points.push([...points[MOVABLE_POINTS]]);
  return points;
}

/** The median code of counts. */
function median(counts) {
  const cumulative = cumulativeCounts(counts);
  let code = 1;
  while (code < 255 && cumulative[code] < cumulative[255] / 2) code++;
  return code;
}

/** cumulative[c]: how many voxels have a code 1..c (code 0, missing, left out). */
function cumulativeCounts(counts) {
  const cumulative = new Float64Array(256);
  for (let code = 1; code < 256; code++)
    cumulative[code] = cumulative[code - 1] + (Number(counts[code]) || 0);
  return cumulative;
}
