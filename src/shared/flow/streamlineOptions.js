// The options of a streamline layout, shared by the converter's --streamlines flags and the
// StreamLineFlowStyle node, with their defaults and checks, and the seeds they describe.
import { gridSeeds, planeSeeds, randomSeeds } from './seeds.js';
import { heightToLayer } from '../levels.js';

export const STREAMLINE_DEFAULTS = Object.freeze({
  seeding: 'plane',
  count: 400,
  height: 2,
  step: 0.5,
  maxLength: 600,
  direction: 'both',
  separation: 6,
  seed: 1,
  maxLines: 400,
});

/**
 * The largest layouts accepted (from a flag, an address or a node's fields): beyond them a page
 * or the converter would integrate for minutes or run out of memory, so they are refused,
 * naming the limit. Lengths are in voxels; steps bound each line's integration each way.
 */
export const STREAMLINE_LIMITS = Object.freeze({
  count: { max: 100000, what: 'seeds' },
  maxLines: { max: 10000, what: 'lines' },
  step: { min: 0.01, max: 10, what: 'voxels' },
  maxLength: { max: 100000, what: 'voxels' },
  separation: { min: 0.1, max: 1000, what: 'voxels' },
  height: { max: 100000, what: 'metres' },
  stepsPerLine: 100000,
});

const SEEDINGS = ['grid', 'random', 'plane', 'list'];
const DIRECTIONS = ['forward', 'backward', 'both'];

/** Checked options over the defaults; throws an Error naming the option and what to give. */
export function streamlineOptions(given = {}) {
  const options = { ...STREAMLINE_DEFAULTS, ...given };
  const positive = (name) => {
    if (!(Number(options[name]) > 0))
      throw new Error(`streamlines: ${name} is ${options[name]}; give a number > 0`);
    options[name] = Number(options[name]);
  };
  if (!SEEDINGS.includes(options.seeding))
    throw new Error(
      `streamlines: seeding "${options.seeding}"; give one of ${SEEDINGS.join(', ')}`,
    );
  if (!DIRECTIONS.includes(options.direction))
    throw new Error(
      `streamlines: direction "${options.direction}"; give one of ${DIRECTIONS.join(', ')}`,
    );
  for (const name of ['count', 'step', 'maxLength', 'separation', 'maxLines']) positive(name);
  if (!(Number(options.height) >= 0))
    throw new Error(`streamlines: height is ${options.height}; give metres ≥ 0`);
  options.height = Number(options.height);
  for (const name of ['count', 'maxLines', 'step', 'maxLength', 'separation', 'height'])
    withinLimit(name, options[name]);
  const steps = options.maxLength / options.step;
  if (steps > STREAMLINE_LIMITS.stepsPerLine)
    throw new Error(
      `streamlines: maxLength ${options.maxLength} at step ${options.step} is ${Math.round(steps)} steps a line, over the limit of ${STREAMLINE_LIMITS.stepsPerLine}; give a shorter maxLength or a longer step`,
    );
  if (options.seeding === 'list' && !(Array.isArray(options.points) && options.points.length))
    throw new Error(
      'streamlines: seeding "list" needs points (x y z in metres from the grid origin)',
    );
  return options;
}

function withinLimit(name, value) {
  const { min = 0, max, what } = STREAMLINE_LIMITS[name];
  if (value > max)
    throw new Error(
      `streamlines: ${name} is ${value}, over the limit of ${max} ${what}; give at most ${max}`,
    );
  if (value < min)
    throw new Error(
      `streamlines: ${name} is ${value}, under the limit of ${min} ${what}; give at least ${min}`,
    );
}

/**
 * The seeds (voxel coordinates) of checked options on a grid of dimensions and spacing; with
 * uneven levels (their centres in metres, src/shared/levels.js) heights become layer coordinates.
 */
export function seedsFor(options, dimensions, spacing, levels = null) {
  const layer = (metres) => (levels ? heightToLayer(levels, metres) : metres / spacing[2]);
  switch (options.seeding) {
    case 'grid':
      return gridSeeds(dimensions, options.count);
    case 'random':
      return randomSeeds(dimensions, options.count, options.seed);
    case 'plane':
      return planeSeeds(dimensions, options.count, layer(options.height));
    default:
      return options.points.map(([x, y, z]) => [x / spacing[0], y / spacing[1], layer(z)]);
  }
}
