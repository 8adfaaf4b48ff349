// Streamlines of a wind field for a layout of options: the one entry point the converter's
// --streamlines and the page's worker share, so both draw the same lines. Bad input (a field that
// is zero everywhere, seeds that all fall in buildings) is an Error with what to change.
import { placeStreamlines } from './placeStreamlines.js';
import { seedsFor, streamlineOptions } from './streamlineOptions.js';
import { speedRange } from './streamlineGeometry.js';

/**
 * @returns {{ lines, range, seconds, seeds, inBuildings, options }} range: speeds at the ends of
 *   the colour map (the options' speedRange, else the 2nd–98th percentiles)
 */
export function computeStreamlines(field, given = {}, source = 'the wind') {
  const options = streamlineOptions(given);
  const started = performance.now();
  if (field.maxSpeed === 0)
    throw new Error(`${source} is zero everywhere (or missing): there are no streamlines to draw`);
  const seeds = seedsFor(options, field.dimensions, field.spacing, field.levels);
  // seeds on a plane keep their layer (pedestrian level stays pedestrian level); others fill space
  const placed = placeStreamlines(field, seeds, { ...options, above: options.seeding !== 'plane' });
  if (placed.lines.length === 0) {
    if (placed.inBuildings + placed.outside === placed.tried)
      throw new Error(
        `${source}: all ${placed.tried} seeds fall in buildings or outside the grid (seeding ${options.seeding}${options.seeding === 'plane' ? ` at ${options.height} m` : ''}); seed higher or elsewhere`,
      );
    throw new Error(
      `${source}: no streamline from ${placed.tried} seeds is longer than a few steps (the wind stagnates or leaves at once); try other seeds or a smaller step`,
    );
  }
  return {
    lines: placed.lines,
    range: options.speedRange ?? speedRange(placed.lines),
    seconds: (performance.now() - started) / 1000,
    seeds: placed.tried,
    inBuildings: placed.inBuildings,
    options,
  };
}
