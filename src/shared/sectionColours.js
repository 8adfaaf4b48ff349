// The sections' colours: a value's colour over the sections' own range (sectionRange.js), through
// the diverging map (divergingMap.js) when the range is signed, else viridis, and the same as a
// table of codes 1..255 for the colour bars (legend.js's drawLegend reads codes over a range), so
// the planes in the scene, the section map and both colour bars are one scale.
import { viridis } from './colorMap.js';
import { rdBu } from './divergingMap.js';

// a missing cell (a building): dark grey, apart from either map's colours
export const MISSING_COLOUR = [40, 40, 40, 255];

/**
 * @param {{ range: number[], diverging: boolean }} scale sectionRange's
 * @returns {{ map: string, range: number[], colour(value: number): number[], table: Uint8Array }}
 *   map: 'RdBu_r' or 'viridis'; colour: RGBA bytes (MISSING_COLOUR for NaN); table: RGBA of
 *   codes 0..255 over `range` (code 1 its low end, 255 its high)
 */
export function sectionColours({ range, diverging }) {
  const map = diverging ? rdBu : viridis;
  const [low, high] = range;
  const colour = (value) =>
    Number.isNaN(value) ? MISSING_COLOUR : [...map((value - low) / (high - low || 1)), 255];
  const table = new Uint8Array(1024);
  for (let code = 1; code < 256; code++) table.set([...map((code - 1) / 254), 255], 4 * code);
  return { map: diverging ? 'RdBu_r' : 'viridis', range, colour, table };
}
