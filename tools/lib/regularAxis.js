// Infers a regular lattice (first value, spacing, count) from the distinct coordinate values seen
// along one axis, and says which value lies off it.

const RELATIVE_TOLERANCE = 1e-3;

/**
 * @param {Float64Array|number[]} distinct the distinct coordinate values, in any order
 * @returns {{ first: number, spacing: number, count: number, offLattice: number[] }} where
 *   offLattice lists the positions (in `distinct`) of values that are not first + n * spacing
 */
export function regularAxis(distinct, fallbackSpacing = 1) {
  const sorted = Float64Array.from(distinct).sort();
  const first = sorted[0];
  if (sorted.length === 1) return { first, spacing: fallbackSpacing, count: 1, offLattice: [] };
  const spacing = modalStep(sorted);
  const offLattice = [];
  for (let n = 0; n < distinct.length; n++) {
    const steps = (distinct[n] - first) / spacing;
    if (Math.abs(steps - Math.round(steps)) > RELATIVE_TOLERANCE) offLattice.push(n);
  }
  const count = Math.round((sorted[sorted.length - 1] - first) / spacing) + 1;
  return { first, spacing, count, offLattice };
}

/** The most common difference between neighbouring sorted values (robust to one stray value). */
function modalStep(sorted) {
  const steps = new Float64Array(sorted.length - 1);
  for (let n = 1; n < sorted.length; n++) steps[n - 1] = sorted[n] - sorted[n - 1];
  steps.sort();
  let best = steps[0];
  let bestCount = 0;
  for (let start = 0; start < steps.length; ) {
    let end = start + 1;
    while (end < steps.length && steps[end] - steps[start] <= RELATIVE_TOLERANCE * steps[start]) end++;
    if (end - start > bestCount) {
      bestCount = end - start;
      best = steps[(start + end) >> 1];
    }
    start = end;
  }
  return best;
}

/** The index of a coordinate on the lattice. */
export function latticeIndex(axis, value) {
  return Math.round((value - axis.first) / axis.spacing);
}
