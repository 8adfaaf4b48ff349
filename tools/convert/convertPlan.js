// The plan of a conversion: one plain object made once from the command line's options
// (tools/convert.js parses them) before anything is read, and all that reading, describing and
// writing the dataset consult: the input of each variable, the wind, the grid and time options,
// the output formats, the buildings and the streamlines.
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { speedName } from './derivedSpeed.js';
import { checkAnomalyNames, derivedRangeNames } from './derivedAnomaly.js';

/**
 * @param {object} options convertDataset's options (tools/convert.js parseConvertArguments)
 * @returns {object} the plan (throws InputError when there is nothing to convert)
 */
export function conversionPlan(options) {
  if (options.variables.length === 0 && !options.buildings && !options.streamlines) {
    throw new InputError(
      'nothing to convert: give at least one --var NAME=SOURCE, --buildings FILE or --streamlines',
    );
  }
  return {
    out: options.out,
    // the dataset's name; a name given also renames a dataset kept from --out
    name: options.name ?? defaultName(options.out),
    nameGiven: Boolean(options.name),
    // what is read: each variable's source, and the paths the output folder must not hold
    inputs: options.variables,
    inputPaths: inputPaths(options),
    missing: options.missing,
    axes: options.axes,
    ranges: options.ranges ?? {},
    units: options.units ?? {},
    wind: options.wind ?? [],
    derived: options.derived !== false,
    // the level anomalies (derivedAnomaly.js): of θ, T and q unless --no-anomaly, of --anomaly's
    // names, and the changes from --anomaly-from's frame
    anomaly: options.anomaly !== false,
    anomalyNames: options.anomalyNames ?? [],
    anomalyFrom: options.anomalyFrom ?? null,
    spacing: options.spacing,
    origin: options.origin,
    crs: options.crs,
    dt: options.dt,
    format: options.format,
    // the scalars' exact float32 values beside their codes (values.zarr), unless --no-values
    values: options.values !== false,
    threads: options.threads,
    // a file, 'mask' or undefined; what convertBuildings reads of the options
    buildings: options.buildings,
    buildingSource: {
      buildings: options.buildings,
      heightField: options.heightField,
      heightUnit: options.heightUnit,
      storeyHeight: options.storeyHeight,
      crs: options.crs,
    },
    maskBuildings: Boolean(options.maskBuildings),
    streamlines: options.streamlines ?? null,
  };
}

function defaultName(out) {
  return out === undefined ? undefined : path.basename(path.resolve(out));
}

/**
 * The paths a conversion reads (the fixed part of each glob, each NetCDF file, the buildings
 * file), which the output folder must not hold.
 */
function inputPaths(options) {
  const paths = options.variables.map(({ source }) => {
    const fixed = source.split(/[*?[{]/)[0];
    return fixed === source ? source.replace(/:[^:/\\]*$/, '') : path.dirname(`${fixed}x`);
  });
  if (options.buildings && options.buildings !== 'mask') paths.push(options.buildings);
  return paths;
}

/** The plan's variable names: well formed, each once, and the wind's, ranges' and units' known. */
export function checkNames(plan) {
  const { inputs, wind, ranges, units, derived } = plan;
  const names = new Set();
  for (const { name } of inputs) {
    if (!/^[A-Za-z_][\w-]*$/.test(name))
      throw new InputError(
        `--var ${name}=…: a name is letters, digits, _ and -, starting with a letter`,
      );
    if (names.has(name)) throw new InputError(`--var ${name}: given twice`);
    names.add(name);
  }
  if (wind.length > 0) checkWindNames(wind, names, derived);
  checkAnomalyNames(plan);
  // the wind's derived speed, and each anomaly, take a --range of their own
  const speed = derived && wind.length > 0 ? speedName('wind') : null;
  const anomalies = derivedRangeNames(plan);
  for (const name of Object.keys(ranges)) {
    if (
      !names.has(name) &&
      !(name === 'wind' && wind.length > 0) &&
      name !== speed &&
      !anomalies.has(name)
    )
      throw new InputError(`--range ${name}=…: no variable of that name`);
  }
  for (const name of Object.keys(units)) {
    if (!names.has(name) && !(name === 'wind' && wind.length > 0))
      throw new InputError(`--units ${name}=…: no variable of that name`);
  }
}

function checkWindNames(wind, names, derived) {
  if (wind.length < 2 || wind.length > 3)
    throw new InputError(`--wind ${wind.join(',')}: give two or three variables, U,V[,W]`);
  for (const name of wind)
    if (!names.has(name))
      throw new InputError(
        `--wind: "${name}" is not one of the --var names (${[...names].join(', ')})`,
      );
  if (names.has('wind'))
    throw new InputError(
      '--var wind: the name "wind" is taken by the --wind vector; name the variable otherwise',
    );
  if (derived && names.has(speedName('wind')))
    throw new InputError(
      `--var ${speedName('wind')}: the name is taken by the speed derived from --wind; name the variable otherwise, or give --no-derived`,
    );
}
