// A perceptually ordered colour map (viridis, sampled at nine stops) for legends and slices.
const STOPS = [
  [68, 1, 84],
  [71, 44, 122],
  [59, 81, 139],
  [44, 113, 142],
  [33, 144, 141],
  [39, 173, 129],
  [92, 200, 99],
  [170, 220, 50],
  [253, 231, 37],
];

/** RGB bytes of the colour map at t in [0, 1]. */
export function viridis(t) {
  const x = Math.min(1, Math.max(0, t)) * (STOPS.length - 1);
  const n = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - n;
  return STOPS[n].map((value, c) => Math.round(value + f * (STOPS[n + 1][c] - value)));
}
