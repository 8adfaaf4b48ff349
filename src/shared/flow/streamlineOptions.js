// The options of a streamline layout, shared by the converter's --streamlines flags and the
// StreamLineFlowStyle node, with their defaults and checks, and the seeds they describe.
import { gridSeeds, planeSeeds, randomSeeds } from './seeds.js';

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
  if (options.seeding === 'list' && !(Array.isArray(options.points) && options.points.length))
    throw new Error(
      'streamlines: seeding "list" needs points (x y z in metres from the grid origin)',
    );
  return options;
}

/** The seeds (voxel coordinates) of checked options on a grid of dimensions and spacing. */
export function seedsFor(options, dimensions, spacing) {
  switch (options.seeding) {
    case 'grid':
      return gridSeeds(dimensions, options.count);
    case 'random':
      return randomSeeds(dimensions, options.count, options.seed);
    case 'plane':
      return planeSeeds(dimensions, options.count, options.height / spacing[2]);
    default:
      return options.points.map((point) => point.map((value, axis) => value / spacing[axis]));
  }
}
