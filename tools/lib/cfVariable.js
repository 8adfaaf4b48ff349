// Interprets one NetCDF variable the CF way (and the WRF way, which is not CF): which dimension is
// time, z, y and x; packing (scale_factor, add_offset), fill and valid ranges; staggered WRF grids
// averaged to mass points; axes flipped so that j runs north and k runs up; the time axis in
// seconds. A description is plain data, so worker threads can read frames from it.
import { InputError } from './InputError.js';
import { regularAxis } from './regularAxis.js';
import { timeAxisSeconds } from './cfTime.js';

const NAME_PATTERNS = {
  t: /^(time|times|t|xtime|ocean_time|record)$/i,
  z: /^(bottom_top|bottom_top_stag|num_metgrid_levels|lev|level|levels|plev|z|zc|zu|zw|zu_3d|zw_3d|height|altitude|depth|isobaric\d*|pressure|sigma|eta|height_above_ground\d*|soil_layers_stag)$/i,
  y: /^(south_north|south_north_stag|lat|latitude|y|yc|yv|rlat|nj|ny)$/i,
  x: /^(west_east|west_east_stag|lon|longitude|x|xc|xu|rlon|ni|nx)$/i,
};
const STANDARD_NAMES = {
  t: /^time$/,
  z: /^(altitude|height|depth|air_pressure|model_level_number|atmosphere_.*coordinate|height_above_.*)$/,
  y: /^(latitude|projection_y_coordinate|grid_latitude)$/,
  x: /^(longitude|projection_x_coordinate|grid_longitude)$/,
};
const PRESSURE_UNITS = /^(pa|hpa|kpa|mbar|millibar|bar|atm)$/i;

/** Which axis (t, z, y, x) a dimension is, from its coordinate variable's attributes or its name. */
function axisOfDimension(nc, dimension, recordDimension) {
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

/**
 * @param {import('./netcdfFile.js').NetcdfFile} nc
 * @param {string} name the variable
 * @param {{ missing?: number }} options
 */
export function describeCfVariable(nc, name, options = {}) {
  const variable = nc.variables.get(name);
  if (!variable) {
    const candidates = [...nc.variables.values()]
      .filter((v) => v.dimensions.length >= 2 && v.type !== 'char')
      .map((v) => `${v.name}(${v.dimensions.join(',')})`);
    throw new InputError(
      `${nc.file}: no variable "${name}"; the file has ${candidates.join(', ') || 'no gridded variables'}`,
    );
  }
  if (variable.type === 'char' || typeof variable.type !== 'string') {
    throw new InputError(`${nc.file}: variable "${name}" is text, not numbers`);
  }
  const recordDimension = [...nc.variables.values()].find((v) => v.name === 'Times')?.dimensions[0];
  const positions = { t: null, z: null, y: null, x: null };
  const squeezed = [];
  variable.dimensions.forEach((dimension, position) => {
    const axis = axisOfDimension(nc, dimension, recordDimension);
    if (axis && positions[axis] === null) positions[axis] = position;
    else if (variable.shape[position] === 1) squeezed.push(position);
    else {
      throw new InputError(
        `${nc.file}: variable "${name}": cannot tell which axis dimension "${dimension}" ` +
          `(${variable.shape[position]}) is, or it repeats an axis; ` +
          `Canyon reads (time, z, y, x) variables with CF axis or standard_name attributes`,
      );
    }
  });
  if (positions.x === null || positions.y === null) {
    throw new InputError(
      `${nc.file}: variable "${name}" has ${variable.dimensions.length} dimension(s) ` +
        `(${variable.dimensions.join(', ') || 'none'}); Canyon needs 2 to 4: (time,) (z,) y, x`,
    );
  }
  const staggered = {};
  for (const axis of ['x', 'y', 'z']) {
    const position = positions[axis];
    staggered[axis] = position !== null && /_stag$/i.test(variable.dimensions[position]);
  }
  const size = (axis) => (positions[axis] === null ? 1 : variable.shape[positions[axis]]);
  const dimensions = ['x', 'y', 'z'].map((axis) => size(axis) - (staggered[axis] ? 1 : 0));
  const frames = positions.t === null ? 1 : size('t');
  if (frames === 0) throw new InputError(`${nc.file}: variable "${name}" has no time steps`);

  const coordinates = {};
  const flip = { x: false, y: false, z: false };
  for (const axis of ['x', 'y', 'z']) {
    const position = positions[axis];
    if (position === null || staggered[axis]) continue;
    const dimension = variable.dimensions[position];
    const coordinate = nc.variables.get(dimension);
    if (!coordinate || coordinate.dimensions.length !== 1) continue;
    const values = Array.from(nc.read(dimension), Number);
    const units = String(coordinate.attributes.units ?? '');
    const down = coordinate.attributes.positive === 'down' || PRESSURE_UNITS.test(units);
    const increasing = values.length < 2 || values[values.length - 1] > values[0];
    // j must run north, k up (slice 0 at the ground)
    flip[axis] = axis === 'z' ? increasing === down : !increasing;
    coordinates[axis] = { values, units, positive: down ? 'down' : 'up' };
  }
  const grid = gridFromCoordinates(nc, dimensions, coordinates);
  const attributes = variable.attributes;
  const scale = Number(attributes.scale_factor ?? 1);
  const offset = Number(attributes.add_offset ?? 0);
  const fills = [attributes._FillValue, attributes.missing_value]
    .flat()
    .filter((v) => v !== undefined && v !== null)
    .map(Number);
  let validMin = -Infinity;
  let validMax = Infinity;
  if (attributes.valid_range !== undefined)
    [validMin, validMax] = [attributes.valid_range].flat().map(Number);
  if (attributes.valid_min !== undefined) validMin = Number(attributes.valid_min);
  if (attributes.valid_max !== undefined) validMax = Number(attributes.valid_max);
  const time = timeAxisSeconds(
    nc,
    positions.t === null ? null : variable.dimensions[positions.t],
    frames,
  );

  return {
    file: nc.file,
    format: nc.format,
    variable: name,
    units: attributes.units !== undefined ? String(attributes.units) : null,
    longName: String(attributes.long_name ?? attributes.description ?? '') || null,
    shape: variable.shape,
    positions,
    squeezed,
    staggered,
    flip,
    frames,
    grid,
    packing: { scale, offset, fills, validMin, validMax, missing: options.missing ?? -1e34 },
    times: time.seconds,
    startTime: time.start,
  };
}

/** Grid spacing and origin from regular coordinate variables, or WRF's DX/DY, else indices. */
function gridFromCoordinates(nc, dimensions, coordinates) {
  const spacing = [null, null, null];
  const origin = [null, null, null];
  let crs = null;
  const levels = {};
  ['x', 'y', 'z'].forEach((axis, a) => {
    const coordinate = coordinates[axis];
    if (!coordinate || coordinate.values.length < 2) return;
    const lattice = regularAxis(coordinate.values);
    if (lattice.offLattice.length === 0) {
      spacing[a] = lattice.spacing;
      origin[a] = lattice.first - lattice.spacing / 2;
    }
    if (axis === 'z' && (lattice.offLattice.length > 0 || coordinate.positive === 'down')) {
      // irregular or pressure levels: kept as they are, bottom first; voxels are one unit tall
      const bottomFirst = [...coordinate.values].sort((p, q) =>
        coordinate.positive === 'down' ? q - p : p - q,
      );
      Object.assign(levels, { values: bottomFirst, units: coordinate.units });
      spacing[a] = null;
      origin[a] = null;
    }
  });
  const degrees =
    /^degrees?/i.test(coordinates.x?.units ?? '') && /^degrees?/i.test(coordinates.y?.units ?? '');
  if (degrees) crs = 'EPSG:4326';
  const dx = Number(nc.attributes.DX);
  const dy = Number(nc.attributes.DY);
  if (spacing[0] === null && Number.isFinite(dx) && dx > 0) [spacing[0], origin[0]] = [dx, 0];
  if (spacing[1] === null && Number.isFinite(dy) && dy > 0) [spacing[1], origin[1]] = [dy, 0];
  return { dimensions, spacing, origin, crs, levels: levels.values ? levels : null };
}

/**
 * Reads time step `t` of a described variable into voxel order (i + nx * (j + ny * k)), unpacked,
 * destaggered and flipped, with NaN for missing values.
 */
export function readCfFrame(nc, description, t) {
  const { positions, shape, staggered, flip, packing, squeezed } = description;
  const fixed = {};
  if (positions.t !== null) fixed[positions.t] = t;
  for (const position of squeezed) fixed[position] = 0;
  const raw = nc.read(description.variable, fixed);
  // the remaining axes in file order, with their C-order strides
  const kept = shape.map((_, position) => position).filter((position) => !(position in fixed));
  const stride = {};
  let step = 1;
  for (let n = kept.length - 1; n >= 0; n--) {
    stride[kept[n]] = step;
    step *= shape[kept[n]];
  }
  const axisStride = (axis) => (positions[axis] === null ? 0 : stride[positions[axis]]);
  const [sx, sy, sz] = ['x', 'y', 'z'].map(axisStride);
  const [nx, ny, nz] = description.grid.dimensions;
  const out = new Float32Array(nx * ny * nz);
  const { scale, offset, fills, validMin, validMax, missing } = packing;
  const unpack = (value) => {
    if (value !== value || fills.includes(value) || value < validMin || value > validMax)
      return NaN;
    const physical = value * scale + offset;
    return physical <= -1e30 || physical === missing ? NaN : physical;
  };
  const half = { x: staggered.x ? sx : 0, y: staggered.y ? sy : 0, z: staggered.z ? sz : 0 };
  for (let k = 0; k < nz; k++) {
    const kk = flip.z ? nz - 1 - k : k;
    for (let j = 0; j < ny; j++) {
      const jj = flip.y ? ny - 1 - j : j;
      let target = nx * (j + ny * k);
      for (let i = 0; i < nx; i++) {
        const ii = flip.x ? nx - 1 - i : i;
        const source = ii * sx + jj * sy + kk * sz;
        let value = unpack(raw[source]);
        if (staggered.x || staggered.y || staggered.z) {
          // the mass point lies halfway between two staggered points
          value = (value + unpack(raw[source + half.x + half.y + half.z])) / 2;
        }
        out[target++] = value;
      }
    }
  }
  return out;
}
