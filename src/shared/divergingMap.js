// A diverging colour map for signed values: ColorBrewer's RdBu reversed as matplotlib's and
// xarray's RdBu_r (blue below 0, red above, white-grey at the middle), the stops the first
// transfer function of a signed variable uses (autoTransfer.js's DIVERGING), read here at any t
// for the sections when their range crosses 0 (sectionRange.js), so that 0 is white.
import { DIVERGING } from './autoTransfer.js';

/** RGB bytes of the map at t in [0, 1] (0.5 the middle, white). */
export function rdBu(t) {
  const x = Math.min(1, Math.max(0, t)) * (DIVERGING.length - 1);
  const n = Math.min(DIVERGING.length - 2, Math.floor(x));
  const f = x - n;
  return DIVERGING[n].map((value, c) => Math.round(value + f * (DIVERGING[n + 1][c] - value)));
}
