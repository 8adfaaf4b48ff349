// The axes of NetCDF variables, the CF way (and the WRF, PALM and DALES ways, which are not all
// CF): which dimension is time, z, y or x; the file's mass grid (the dimension most variables use
// on each axis); its cells in output order (j north, k up), with PALM's ghost level dropped; and
// how a staggered variable's faces (PALM xu/yv/zw_3d, DALES xm/ym/zm, WRF *_stag) average onto
// those cells. Everything returned is plain data, so worker threads can read frames from it.
import { coordinateLattice, regularAxis } from '../../convert/regularAxis.js';

const NAME_PATTERNS = {
  t: /^(time|times|t|xtime|ocean_time|record)$/i,
  z: /^(bottom_top|bottom_top_stag|num_metgrid_levels|lev|level|levels|plev|z|zc|zu|zw|zu_3d|zw_3d|zt|zm|height|altitude|depth|isobaric\d*|pressure|sigma|eta|height_above_ground\d*|soil_layers_stag)$/i,
  y: /^(south_north|south_north_stag|lat|latitude|y|yc|yv|yt|ym|rlat|nj|ny)$/i,
  x: /^(west_east|west_east_stag|lon|longitude|x|xc|xu|xt|xm|rlon|ni|nx)$/i,
};
const STANDARD_NAMES = {
  t: /^time$/,
  z: /^(altitude|height|depth|air_pressure|model_level_number|atmosphere_.*coordinate|height_above_.*)$/,
  y: /^(latitude|projection_y_coordinate|grid_latitude)$/,
  x: /^(longitude|projection_x_coordinate|grid_longitude)$/,
};
/** Names of face (staggered) axes: they lose a tie for the mass grid. */
const FACE_NAMES = /^(xu|yv|zw|zw_3d|xm|ym|zm)$|_stag$/i;
export const PRESSURE_UNITS = /^(pa|hpa|kpa|mbar|millibar|bar|atm)$/i;
const METRES = /^(m|meters?|metres?)$/i;
const TOLERANCE = 1e-3;

/**
 * Which axis (t, z, y, x) a dimension is: as the user said (--axis NAME=AXIS, kept on the file
 * as axisOverrides), else from its coordinate variable's attributes or its name.
 */
export function axisOfDimension(nc, dimension, recordDimension) {
  const given = nc.axisOverrides?.[dimension];
  if (given) return given;
  const coordinate = nc.variables.get(dimension);
  const attributes = coordinate?.attributes ?? {};
  const axis = String(attributes.axis ?? '').toLowerCase();
  if (['t', 'z', 'y', 'x'].includes(axis)) return axis;
  const standard = String(attributes.standard_name ?? '');
  for (const [name, pattern] of Object.entries(STANDARD_NAMES))
    if (pattern.test(standard)) return name;
  const units = String(attributes.units ?? '');
  if (/\bsince\b/.test(units)) return 't';
  if (/^degrees?_?(north|n)$/i.test(units)) return 'y';
  if (/^degrees?_?(east|e)$/i.test(units)) return 'x';
  if (attributes.positive !== undefined || PRESSURE_UNITS.test(units)) return 'z';
  const type = String(attributes._CoordinateAxisType ?? '').toLowerCase();
  if (type === 'time') return 't';
  if (type === 'lat' || type === 'geoy') return 'y';
  if (type === 'lon' || type === 'geox') return 'x';
  if (['height', 'pressure', 'geoz'].includes(type)) return 'z';
  for (const [name, pattern] of Object.entries(NAME_PATTERNS))
    if (pattern.test(dimension)) return name;
  if (dimension === recordDimension) return 't';
  return null;
}

/** WRF names its record dimension by the Times variable. */
export function recordDimensionOf(nc) {
  return nc.variables.get('Times')?.dimensions[0];
}

/**
 * The mass grid of a file: on each of x, y, z the dimension that most gridded variables use
 * (ties go to names that are not face names), or null where no variable has that axis.
 */
export function massDimensions(nc) {
  const record = recordDimensionOf(nc);
  const counts = { x: new Map(), y: new Map(), z: new Map() };
  for (const variable of nc.variables.values()) {
    if (variable.dimensions.length < 2 || variable.type === 'char') continue;
    for (const dimension of variable.dimensions) {
      const axis = axisOfDimension(nc, dimension, record);
      if (axis in counts) counts[axis].set(dimension, (counts[axis].get(dimension) ?? 0) + 1);
    }
  }
  const mass = {};
  for (const [axis, count] of Object.entries(counts)) {
    const ranked = [...count].sort(
      ([a, m], [b, n]) => n - m || FACE_NAMES.test(a) - FACE_NAMES.test(b),
    );
    mass[axis] = ranked[0]?.[0] ?? null;
  }
  return mass;
}

/**
 * The cells along one axis of the output grid, from a dimension and its coordinate variable.
 * indices[i]: the file index of output cell i; centres[i]: its coordinate (null without one).
 */
export function axisCells(nc, dimension, axis) {
  const size = nc.dimensions.get(dimension);
  const coordinate = nc.variables.get(dimension);
  if (!coordinate || coordinate.dimensions.length !== 1 || coordinate.type === 'char')
    return plainCells(dimension, size);
  const values = Array.from(nc.read(dimension), Number);
  const units = String(coordinate.attributes.units ?? '');
  const down = coordinate.attributes.positive === 'down' || PRESSURE_UNITS.test(units);
  const increasing = values.length < 2 || values[values.length - 1] > values[0];
  // j must run north, k up (slice 0 at the ground)
  const flip = axis === 'z' ? increasing === down : !increasing;
  const lattice = coordinateLattice(values, {
    ghost: axis === 'z' && !down,
    lowestFace: axis === 'z' ? lowestFace(nc, dimension) : undefined,
  });
  const indices = Array.from({ length: lattice.count }, (_, i) =>
    flip ? lattice.start + lattice.count - 1 - i : lattice.start + i,
  );
  const cells = {
    dimension,
    size,
    indices,
    centres: indices.map((n) => values[n]),
    units,
    positive: down ? 'down' : 'up',
    flip,
    spacing: null,
    origin: null,
    levels: null,
    ghost: lattice.ghost,
  };
  if (values.length < 2) return cells;
  if (lattice.kind === 'regular' && !(axis === 'z' && down)) {
    // the spacing and first centre as the scattered-lattice fit gives them, as before
    const fit = regularAxis(lattice.ghost === null ? values : cells.centres);
    cells.spacing = fit.spacing;
    cells.origin = fit.first - fit.spacing / 2;
  } else if (axis === 'z') {
    // irregular or pressure levels: kept as they are, bottom first
    cells.levels = [...cells.centres].sort((p, q) => (down ? q - p : p - q));
    if (!down && METRES.test(units)) {
      // heights in metres (a stretched grid): layer centres above the bottom face, which is the
      // ghost level's (PALM), the lowest face of a face axis, else 0; drawn at their heights
      const bottom = lattice.ghost ?? lowestFace(nc, dimension) ?? 0;
      cells.origin = bottom;
      cells.heights = cells.levels.map((centre) => centre - bottom);
    }
  }
  return cells;
}

/** The lowest value of the file's face axis in z beside a centre axis (zw_3d beside zu_3d). */
function lowestFace(nc, dimension) {
  for (const variable of nc.variables.values()) {
    const [only] = variable.dimensions;
    if (variable.dimensions.length !== 1 || only !== variable.name || only === dimension) continue;
    if (!FACE_NAMES.test(only) || axisOfDimension(nc, only) !== 'z') continue;
    return Math.min(...Array.from(nc.read(only), Number));
  }
  return undefined;
}

function plainCells(dimension, size) {
  return {
    dimension,
    size,
    indices: Array.from({ length: size }, (_, i) => i),
    centres: null,
    units: '',
    positive: 'up',
    flip: false,
    spacing: null,
    origin: null,
    levels: null,
    ghost: null,
  };
}

/**
 * How a variable's dimension along one axis maps onto the output cells: lower[i] and upper[i]
 * are the file indices averaged for cell i (equal when the variable sits on the cells; -1 for a
 * face outside the file). A dimension that is not the mass one is destaggered when its
 * coordinates lie halfway between the mass centres, or, without coordinates, when it has one
 * point more (WRF); otherwise it keeps its own cells, and a differing grid is refused later.
 */
export function axisSampling(nc, axis, dimension, mass) {
  const size = nc.dimensions.get(dimension);
  if (mass && mass !== dimension) {
    const cells = axisCells(nc, mass, axis);
    const faces = faceIndices(nc, dimension, size, cells);
    if (faces) return { cells, ...faces, staggered: dimension };
  }
  if (/_stag$/i.test(dimension)) {
    // a WRF staggered dimension without its mass dimension: halfway by definition
    const cells = plainCells(dimension, size - 1);
    return {
      cells,
      lower: cells.indices,
      upper: cells.indices.map((n) => n + 1),
      staggered: dimension,
    };
  }
  const cells = axisCells(nc, dimension, axis);
  return { cells, lower: cells.indices, upper: cells.indices, staggered: null };
}

/**
 * The faces on either side of each cell centre, found by coordinate value: the one face between
 * it and each neighbour centre (mirrored at the ends), with the centre halfway between its two
 * faces, as on an Arakawa C grid (stretched ones too); null when the dimension is no such grid.
 */
function faceIndices(nc, dimension, size, cells) {
  const coordinate = nc.variables.get(dimension);
  const hasCoordinate = coordinate?.dimensions.length === 1 && coordinate.type !== 'char';
  if (!hasCoordinate || !cells.centres) {
    if (hasCoordinate || cells.centres || size !== cells.size + 1 || cells.ghost !== null)
      return null;
    return { lower: cells.indices, upper: cells.indices.map((n) => n + 1) };
  }
  const faces = Array.from(nc.read(dimension), Number);
  const centres = cells.centres;
  if (centres.length < 2) return null;
  const lower = [];
  const upper = [];
  for (let i = 0; i < centres.length; i++) {
    const centre = centres[i];
    const previous = i > 0 ? centres[i - 1] : 2 * centre - centres[i + 1];
    const next = i < centres.length - 1 ? centres[i + 1] : 2 * centre - centres[i - 1];
    lower.push(faceBetween(faces, previous, centre));
    upper.push(faceBetween(faces, centre, next));
    if (lower[i] === -2 || upper[i] === -2) return null;
    if (lower[i] >= 0 && upper[i] >= 0) {
      const [low, high] = [faces[lower[i]], faces[upper[i]]];
      if (Math.abs(centre - (low + high) / 2) > TOLERANCE * Math.abs(high - low)) return null;
    } else if (i > 0 && i < centres.length - 1) return null;
    // (only an end cell may lack the face beyond the file's last one)
    else if (lower[i] < 0 && upper[i] < 0) return null;
  }
  return { lower, upper };
}

/** The index of the one face strictly between two coordinates; -1 if none, -2 if several. */
function faceBetween(faces, a, b) {
  const [low, high] = a < b ? [a, b] : [b, a];
  const margin = TOLERANCE * (high - low);
  let found = -1;
  for (let n = 0; n < faces.length; n++) {
    if (faces[n] <= low + margin || faces[n] >= high - margin) continue;
    if (found >= 0) return -2;
    found = n;
  }
  return found;
}
