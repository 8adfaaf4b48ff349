// What a PALM static driver holds, for --inspect: the input that gives a PALM run its terrain,
// buildings and surface types (never model output), and the horizontal grid it shares with the
// run's output, so that --inspect of either can say which driver goes with which output. Buildings
// themselves are read by tools/buildings/palmStaticSource.js, which decides what --buildings takes.
import { hasBuildings } from '../buildings/palmStaticSource.js';
import { gridMappingCrs } from '../formats/netcdf/cfGeoreference.js';

/** The driver's variables of surface types and properties (PALM's static driver standard). */
const SURFACES = [
  'building_type',
  'pavement_type',
  'soil_type',
  'street_type',
  'vegetation_type',
  'water_type',
  'surface_fraction',
  'albedo_type',
  'lad',
  'bad',
  'tree_id',
];

/** Whether an opened NetCDF file is a PALM static driver: buildings, or terrain and no time. */
export function isStaticDriver(nc) {
  if (hasBuildings(nc)) return true;
  const timed = [...nc.variables.values()].some((variable) =>
    variable.dimensions.some((dimension) => /^time$/i.test(dimension)),
  );
  return nc.variables.has('zt') && !timed && SURFACES.some((name) => nc.variables.has(name));
}

/** Whether an opened NetCDF file is PALM output (its title or VAR_LIST say so). */
export function isPalmOutput(nc) {
  const { title, source, VAR_LIST: list } = nc.attributes;
  return !isStaticDriver(nc) && (/\bPALM\b/.test(`${title ?? ''} ${source ?? ''}`) || !!list);
}

/**
 * The columns of a PALM file (driver or output) on the map: x and y counts and spacing, the
 * south-west corner of cell (0, 0) (origin_x/y plus the first cell's face) and rotation_angle.
 * @returns {{ columns: number[], spacing: number[], corner: number[], rotation: number } | null}
 */
export function horizontalGrid(nc) {
  const axes = ['x', 'y'].map((name) => regularAxis(nc, name));
  if (axes.some((axis) => !axis)) return null;
  const origin = ['origin_x', 'origin_y'].map((key) => finiteOr(nc.attributes[key], 0));
  return {
    columns: axes.map((axis) => axis.count),
    spacing: axes.map((axis) => axis.spacing),
    corner: axes.map((axis, a) => origin[a] + axis.first - axis.spacing / 2),
    rotation: finiteOr(nc.attributes.rotation_angle, 0),
  };
}

/** Whether two PALM files lie on the same columns: counts, cell size, corner and rotation. */
export function sameColumns(a, b) {
  if (!a || !b) return false;
  const near = (p, q, tolerance) => Math.abs(p - q) <= tolerance;
  return (
    a.columns.every((count, n) => count === b.columns[n]) &&
    a.spacing.every((size, n) => near(size, b.spacing[n], 1e-6 * size)) &&
    a.corner.every((corner, n) => near(corner, b.corner[n], a.spacing[n] / 2)) &&
    near(a.rotation, b.rotation, 1e-6)
  );
}

/**
 * What a static driver holds: its grid, buildings (count, ids, heights, 3-D layers), terrain and
 * surface variables. Reads the 2-D fields and the z axis, never buildings_3d's flags.
 */
export function readStaticDriver(nc) {
  const anyField = ['buildings_2d', 'buildings_3d', 'zt'].find((name) => nc.variables.has(name));
  const ids = summarise(nc, 'building_id', { distinct: true });
  const heights = summarise(nc, 'buildings_2d', { positive: true });
  const z = nc.variables.has('buildings_3d') ? summarise(nc, 'z') : null;
  return {
    dimensions: [...nc.dimensions],
    grid: horizontalGrid(nc),
    originZ: finiteOr(nc.attributes.origin_z, 0),
    crs: anyField ? gridMappingCrs(nc, nc.variables.get(anyField)) : null,
    buildings: hasBuildings(nc)
      ? {
          count: ids ? ids.distinct : null,
          ids: ids?.range ?? null,
          heights: heights?.range ?? null,
          layers: z?.range ? { count: z.count, z: z.range } : null,
        }
      : null,
    terrain: summarise(nc, 'zt')?.range ?? null,
    surfaces: SURFACES.filter((name) => nc.variables.has(name)),
    cutCells: [...nc.variables.keys()].some((name) => name.startsWith('cct_')),
  };
}

/** A 1-D coordinate's first value, spacing and count, when it is evenly spaced. */
function regularAxis(nc, name) {
  const variable = nc.variables.get(name);
  if (!variable || variable.dimensions.length !== 1) return null;
  const values = Array.from(nc.read(name), Number);
  const spacing = values.length > 1 ? values[1] - values[0] : 1;
  const even = values.every(
    (value, n) => Math.abs(value - values[0] - n * spacing) <= 1e-3 * spacing,
  );
  return spacing > 0 && even ? { first: values[0], spacing, count: values.length } : null;
}

/**
 * A variable's valid values (not its fill value, finite; > 0 with `positive`) in one pass over
 * the typed array, so a city's 2-D fields cost no copy: how many, their range, how many distinct.
 * @returns {{ count: number, range: number[] | null, distinct: number | null } | null} null when
 *   the variable is absent
 */
function summarise(nc, name, { positive = false, distinct = false } = {}) {
  const variable = nc.variables.get(name);
  if (!variable) return null;
  const fill = Number(variable.attributes._FillValue);
  const values = nc.read(name);
  const seen = distinct ? new Set() : null;
  let [count, low, high] = [0, Infinity, -Infinity];
  for (let n = 0; n < values.length; n++) {
    const value = Number(values[n]);
    if (!Number.isFinite(value) || value === fill || (positive && !(value > 0))) continue;
    count++;
    if (value < low) low = value;
    if (value > high) high = value;
    seen?.add(value);
  }
  return { count, range: count > 0 ? [low, high] : null, distinct: seen ? seen.size : null };
}

function finiteOr(value, fallback) {
  const number = Number(value);
  return value !== undefined && value !== null && Number.isFinite(number) ? number : fallback;
}
