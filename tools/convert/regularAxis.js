// Infers a regular lattice (first value, spacing, count) from the distinct coordinate values seen
// along one axis, and says which values lie off it.

const RELATIVE_TOLERANCE = 1e-3;
const CANDIDATE_STEPS = 6;

/**
 * @param {Float64Array|number[]} distinct the distinct coordinate values, in any order
 * @returns {{ first: number, spacing: number, count: number, offLattice: number[] }} where
 *   offLattice lists the positions (in `distinct`) of values that are not first + n * spacing
 */
export function regularAxis(distinct, fallbackSpacing = 1) {
  const sorted = Float64Array.from(distinct).sort();
  if (sorted.length === 1)
    return { first: sorted[0], spacing: fallbackSpacing, count: 1, offLattice: [] };
  // the lattice (step and anchor) that holds the most values; a stray value cannot win
  const anchors = [
    ...new Set([sorted[0], sorted[1], sorted[sorted.length >> 1], sorted[sorted.length - 1]]),
  ];
  let best = null;
  for (const step of commonSteps(sorted)) {
    for (const anchor of anchors) {
      let on = 0;
      for (const value of sorted) if (onLattice(value, anchor, step)) on++;
      if (!best || on > best.on || (on === best.on && step > best.step))
        best = { step, anchor, on };
    }
  }
  const { step: spacing, anchor } = best;
  const offLattice = [];
  let first = Infinity;
  let last = -Infinity;
  for (let n = 0; n < distinct.length; n++) {
    if (!onLattice(distinct[n], anchor, spacing)) offLattice.push(n);
    else {
      first = Math.min(first, distinct[n]);
      last = Math.max(last, distinct[n]);
    }
  }
  return { first, spacing, count: Math.round((last - first) / spacing) + 1, offLattice };
}

function onLattice(value, anchor, step) {
  const steps = (value - anchor) / step;
  return Math.abs(steps - Math.round(steps)) <= RELATIVE_TOLERANCE;
}

/** The most frequent differences between neighbouring sorted values, most frequent first. */
function commonSteps(sorted) {
  const steps = new Float64Array(sorted.length - 1);
  for (let n = 1; n < sorted.length; n++) steps[n - 1] = sorted[n] - sorted[n - 1];
  steps.sort();
  const clusters = [];
  for (let start = 0; start < steps.length;) {
    let end = start + 1;
    while (end < steps.length && steps[end] - steps[start] <= RELATIVE_TOLERANCE * steps[start])
      end++;
    clusters.push({ step: steps[(start + end) >> 1], count: end - start });
    start = end;
  }
  return clusters
    .sort((a, b) => b.count - a.count)
    .slice(0, CANDIDATE_STEPS)
    .map((cluster) => cluster.step);
}

/** The index of a coordinate on the lattice. */
export function latticeIndex(axis, value) {
  return Math.round((value - axis.first) / axis.spacing);
}

/**
 * The cells of an ordered coordinate variable (a model's level or column centres, as written):
 * a regular lattice, a regular lattice below whose first centre the model wrote one ghost level
 * (PALM's zu_3d = 0, 1, 3, 5 …: level 0 lies below the lowest face, underground), or irregular.
 * @param {ArrayLike<number>} values centres in file order, increasing or decreasing
 * @param {{ ghost?: boolean, lowestFace?: number }} options whether a ghost level at the low end
 *   may be dropped; lowestFace: where the model's face axis starts (PALM's zw_3d), which tells a
 *   ghost level on a stretched axis too
 * @returns {{ kind: 'regular' | 'irregular', start: number, count: number, spacing: number | null,
 *   low: number, ghost: number | null }} start and count: the kept file indices; low: the lowest
 *   kept centre; ghost: the dropped value, if any
 */
export function coordinateLattice(values, options = {}) {
  const all = Array.from(values, Number);
  const increasing = all.length < 2 || all[all.length - 1] >= all[0];
  // in ascending order, so the ghost level is always the first
  const sorted = increasing ? all : [...all].reverse();
  const regular = (list) => {
    if (list.length < 2) return null;
    const step = list[1] - list[0];
    if (!(step > 0)) return null;
    for (let n = 2; n < list.length; n++)
      if (Math.abs(list[n] - list[n - 1] - step) > RELATIVE_TOLERANCE * step) return null;
    return step;
  };
  const spacing = regular(sorted);
  if (spacing !== null || sorted.length < 2)
    return { kind: 'regular', start: 0, count: all.length, spacing, low: sorted[0], ghost: null };
  const rest = regular(sorted.slice(1));
  // PALM writes its ghost level at the lowest face, half a cell below the first centre
  const atLowestFace =
    rest !== null && Math.abs(sorted[1] - rest / 2 - sorted[0]) <= RELATIVE_TOLERANCE * rest;
  const onFace =
    options.lowestFace !== undefined &&
    Math.abs(sorted[0] - options.lowestFace) <= RELATIVE_TOLERANCE * (sorted[1] - sorted[0]);
  if (options.ghost && sorted.length >= 4 && (atLowestFace || onFace)) {
    return {
      kind: rest === null ? 'irregular' : 'regular',
      start: increasing ? 1 : 0,
      count: all.length - 1,
      spacing: rest,
      low: sorted[1],
      ghost: sorted[0],
    };
  }
  return {
    kind: 'irregular',
    start: 0,
    count: all.length,
    spacing: null,
    low: sorted[0],
    ghost: null,
  };
}
