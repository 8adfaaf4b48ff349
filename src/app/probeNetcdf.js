// The probes' numbers as a classic NetCDF-3 file following CF-1.8, which xarray, ncdump, Panoply
// and the netCDF libraries open as they are. Its layout (ncdump -h of a file with a start time and
// a CRS; V stands for the dataset's variable, renamed V_value if it clashes with a name below):
//   dimensions: probe = P ; time = T ; z = NZ ;
//   int probe(probe)             the probe's number on the plots (1, 2, …)
//   double time(time)            "seconds since <startTime>" (standard_name time, calendar
//                                standard), or "s" from the first frame without a start time
//   double z(z)                  the layers' centres above the grid's bottom face, m, positive up
//   double probe_x(probe), probe_y(probe)   the voxel's centre in the grid's frame, m from its
//                                origin corner (x along the grid's rows, y along its columns)
//   double probe_z(probe)        the voxel's centre above the grid's bottom face, m, positive up
//   double probe_easting(probe), probe_northing(probe)   the same point in the grid's CRS
//                                (attribute crs; only when the dataset has one)
//   double profile_time          the time of the profiles: the frame shown
//   float V(probe, time)         the time series, with units, long_name, _FillValue where missing
//   float V_profile(probe, z)    each probe's column at profile_time
// The probes' coordinates are auxiliary (a probe's height is probe_z, z being the profile's
// axis). Global attributes: Conventions, title, source, history, and the grid's origin, CRS
// and rotation. Pure: the page writes it (probeNetcdf), a test reads its layout (probeNetcdfSpec).
import { writeNetcdf3 } from '../shared/netcdf3Writer.js';
import { secondsUnits } from './utcTimes.js';
import { mapPosition, voxelCentre } from './probeCoordinates.js';
import { formatMeasured } from '../shared/valueFormat.js';

/** NetCDF's default fill value of a float (NC_FILL_FLOAT), which every reader knows. */
export const FILL_FLOAT = 9.969209968386869e36;
const COORDINATE_NAMES = ['probe', 'time', 'z', 'profile_time'];

/**
 * @typedef {import('./probeTable.js').ProbeValues} ProbeValues
 * @typedef {{ dataset: object, variable: string, probes: ProbeValues[], frame: number,
 *   quantum?: number | null, created?: string }} ProbeExport `frame` the frame shown (its profile goes
 *   out), `quantum` the values' precision (src/shared/valueFormat.js, said in a comment), `created`
 *   the date for `history`
 */

/**
 * The file's description for the NetCDF-3 writer (src/shared/netcdf3Writer.js).
 * @param {ProbeExport} options
 * @returns {import('../shared/netcdf3Writer.js').Netcdf3Spec}
 */
export function probeNetcdfSpec({ dataset, variable, probes, frame, quantum, created }) {
  const { grid, times } = dataset;
  const name = COORDINATE_NAMES.some((n) => variable === n || variable.startsWith('probe_'))
    ? `${variable}_value`
    : variable;
  const centres = probes.map((probe) => voxelCentre(grid, probe.voxel));
  const mapped = grid.crs ? centres.map((centre) => mapPosition(grid, centre)) : null;
  const timeAttributes = timeAttributesOf(dataset.startTime);
  const nz = grid.dimensions[2];
  return {
    version: 1,
    dimensions: { probe: probes.length, time: times.length, z: nz },
    attributes: globalAttributes(dataset, variable, probes.length, created),
    variables: [
      ...coordinateVariables({ grid, times, frame, centres, mapped, timeAttributes }),
      ...dataVariables({ dataset, variable, name, probes, frame, quantum, mapped }),
    ],
  };
}

/**
 * The probes' file as bytes, to save as NAME.nc.
 * @param {ProbeExport} options
 * @returns {Uint8Array}
 */
export function probeNetcdf(options) {
  return writeNetcdf3(probeNetcdfSpec(options));
}

function globalAttributes(dataset, variable, count, created) {
  const { grid } = dataset;
  return {
    Conventions: 'CF-1.8',
    title: `${dataset.name ?? 'Canyon dataset'}: ${variable} at ${count} probe${count === 1 ? '' : 's'}`,
    source: 'Canyon viewer, the probe export (time series and vertical profiles of voxels)',
    ...(created ? { history: `${created}: written by the Canyon viewer's probe export` } : {}),
    ...(grid.origin ? { grid_origin: { type: 'double', values: grid.origin } } : {}),
    ...(grid.crs ? { grid_crs: grid.crs } : {}),
    ...(grid.rotation ? { grid_rotation: { type: 'double', values: [grid.rotation] } } : {}),
  };
}

function timeAttributesOf(startTime) {
  const units = secondsUnits(startTime);
  return startTime && units !== 's'
    ? { standard_name: 'time', long_name: 'time', units, calendar: 'standard' }
    : { long_name: 'time after the first frame', units };
}

function coordinateVariables({ grid, times, frame, centres, mapped, timeAttributes }) {
  const metres = (long_name, extra = {}) => ({ long_name, units: 'm', ...extra });
  const along = (axis) => centres.map((centre) => centre[axis]);
  const probeVariable = (name, data, attributes) => ({
    name,
    dimensions: ['probe'],
    type: 'double',
    attributes,
    data,
  });
  const levels = Array.from(
    { length: grid.dimensions[2] },
    (_, k) => voxelCentre(grid, [0, 0, k])[2],
  );
  return [
    {
      name: 'probe',
      dimensions: ['probe'],
      type: 'int',
      attributes: { long_name: "the probe's number on the viewer's plots" },
      data: centres.map((_, n) => n + 1),
    },
    {
      name: 'time',
      dimensions: ['time'],
      type: 'double',
      attributes: { ...timeAttributes, axis: 'T' },
      data: times,
    },
    {
      name: 'z',
      dimensions: ['z'],
      type: 'double',
      attributes: metres("height of the layer's centre above the grid's bottom face", {
        positive: 'up',
        axis: 'Z',
      }),
      data: levels,
    },
    probeVariable('probe_x', along(0), metres("x of the voxel's centre from the grid's origin")),
    probeVariable('probe_y', along(1), metres("y of the voxel's centre from the grid's origin")),
    probeVariable(
      'probe_z',
      along(2),
      metres("height of the voxel's centre above the grid's bottom face", { positive: 'up' }),
    ),
    ...(mapped ? mapVariables(mapped, grid.crs, probeVariable) : []),
    {
      name: 'profile_time',
      dimensions: [],
      type: 'double',
      attributes: { ...timeAttributes, long_name: 'time of the profiles (the frame shown)' },
      data: [times[frame]],
    },
  ];
}

function mapVariables(mapped, crs, probeVariable) {
  const on = (standard_name, long_name) => ({ standard_name, long_name, units: 'm', crs });
  return [
    probeVariable(
      'probe_easting',
      mapped.map((point) => point[0]),
      on('projection_x_coordinate', `easting of the voxel's centre in ${crs}`),
    ),
    probeVariable(
      'probe_northing',
      mapped.map((point) => point[1]),
      on('projection_y_coordinate', `northing of the voxel's centre in ${crs}`),
    ),
  ];
}

function dataVariables({ dataset, variable, name, probes, frame, quantum, mapped }) {
  const entry = dataset.variables[variable];
  const where = `probe_x probe_y${mapped ? ' probe_easting probe_northing' : ''}`;
  const attributes = (long_name, coordinates) => ({
    long_name,
    ...(entry.units ? { units: entry.units } : {}),
    _FillValue: { type: 'float', values: [FILL_FLOAT] },
    coordinates,
    ...(quantum > 0 ? { comment: precisionComment(entry, quantum) } : {}),
  });
  const filled = (values) => values.map((value) => (Number.isFinite(value) ? value : FILL_FLOAT));
  const longName = entry.longName ?? variable;
  return [
    {
      name,
      dimensions: ['probe', 'time'],
      type: 'float',
      attributes: attributes(longName, `${where} probe_z`),
      data: probes.flatMap((probe) => filled(probe.series)),
    },
    {
      name: `${name}_profile`,
      dimensions: ['probe', 'z'],
      type: 'float',
      attributes: attributes(`${longName} in the probe's column`, `${where} profile_time`),
      data: probes.flatMap((probe) => filled(probe.columns[frame])),
    },
  ];
}

/** What an 8-bit value is worth, said where a reader of the file sees it. */
function precisionComment(entry, step) {
  const units = entry.units ? ` ${entry.units}` : '';
  return (
    `decoded from the dataset's 8-bit codes: values lie on steps of ${step.toPrecision(3)}${units} ` +
    `from ${formatMeasured(entry.range[0], step)}${units}, each within half a step of the simulated value`
  );
}
