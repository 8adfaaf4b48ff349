// NetCDF-3 (CDF-1, CDF-2, CDF-5) and NetCDF-4 (HDF5) files, the CF, WRF, PALM and DALES ways:
// FILE:VARIABLE, or a glob of files of one run ('wrfout_d01_*:T'), every time step a frame.
import { InputError } from '../../support/InputError.js';
import { openNetcdf } from './netcdfFile.js';
import { describeCfVariable, readCfBands, readCfFrame } from './cfVariable.js';
import { orderSeries } from './series.js';
import { derivedVariables, describeWrfVariable, isWrf, readWrfFrame } from './wrf.js';
import { printablePath } from '../../io/printable.js';

export const name = 'netcdf';
export const describes = 'NetCDF-3/NetCDF-4 files (CF, WRF, PALM, DALES) as FILE:VARIABLE';
export const misnamed = /\.(nc|nc3|nc4|cdf|netcdf|h5|hdf5)$/i;

const HDF5 = [0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a];

export function detect(head) {
  const classic = head.length >= 4 && head.toString('latin1', 0, 3) === 'CDF';
  if (classic && [1, 2, 5].includes(head[3])) return 'bytes';
  return HDF5.every((byte, n) => head[n] === byte) ? 'bytes' : null;
}

/** The files, opened one after the other (their headers only: frames are read by offset). */
export async function open(files) {
  const opened = [];
  try {
    for (const file of files) opened.push(await openNetcdf(file));
  } catch (error) {
    close(opened);
    throw error;
  }
  return opened;
}

/**
 * --axis NAME=x|y|z|t for dimensions no convention names (an ERA `month` axis): each must be a
 * dimension of the files; the choice travels with the descriptions the workers read.
 */
function applyAxes(files, axes = {}) {
  for (const [dimension, axis] of Object.entries(axes)) {
    if (!files[0].dimensions.has(dimension))
      throw new InputError(
        `--axis ${dimension}=${axis}: ${printablePath(files[0].file)} has no dimension "${dimension}" (it has ${[...files[0].dimensions.keys()].join(', ')})`,
      );
  }
  for (const nc of files) nc.axisOverrides = axes;
}

/** Its format and dimensions, for --inspect. */
export function summary(files) {
  return { format: files[0].format, dimensions: [...files[0].dimensions] };
}

/** The variables a --var may name: numbers on two or more dimensions. */
export function variables(files) {
  const derived = isWrf(files[0]) ? derivedVariables(files[0]) : [];
  return (
    [...files[0].variables.values()]
      // (text: NetCDF-3 char, HDF5 fixed-length strings such as WRF's Times)
      .filter(
        (variable) => variable.dimensions.length >= 2 && !/^(char|[AS]\d*)$/.test(variable.type),
      )
      .map((variable) => ({
        name: variable.name,
        dimensions: variable.dimensions,
        shape: variable.shape,
        units: variable.attributes.units ?? null,
      }))
      // and WRF's derived ones (theta, tk, pressure)
      .concat(derived)
  );
}

export function metadata(files, variable, options) {
  applyAxes(files, options.axes);
  // WRF output is read its own way (wrf.js), its files together (its levels are their mean)
  const { parts, notes } = isWrf(files[0])
    ? describeWrfVariable(files, variable, options)
    : { parts: files.map((nc) => describeCfVariable(nc, variable, options)), notes: [] };
  const series = orderSeries(parts);
  const [first] = series.parts;
  const last = series.parts.at(-1);
  return {
    label:
      files.length === 1
        ? `${first.file}:${variable}`
        : `${files.length} files (${first.file} … ${last.file}):${variable}`,
    frames: series.parts.flatMap((description) =>
      Array.from({ length: description.frames }, (_, t) => ({ kind: name, description, t })),
    ),
    units: first.units,
    longName: first.longName,
    grid: first.grid,
    times: series.times,
    startTime: series.startTime,
    notes: [...new Set([...series.parts.flatMap((part) => part.notes), ...notes])],
    description: first,
  };
}

/** A frame is a time step of a variable of a file. */
export function label(frame) {
  const { file, variable } = frame.description;
  return `${printablePath(file)}:${printablePath(variable)} time step ${frame.t}`;
}

const openFiles = new Map();

/** The file of a frame, kept open in this worker for its next frames. */
async function openedFile(description) {
  let nc = openFiles.get(description.file);
  if (!nc) {
    nc = await openNetcdf(description.file);
    openFiles.set(description.file, nc);
  }
  return nc;
}

/** One time step; the file stays open in this worker for its next frames. */
export async function readFrame(frame) {
  const { description, t } = frame;
  const nc = await openedFile(description);
  const values = description.wrf
    ? readWrfFrame(nc, description, t)
    : readCfFrame(nc, description, t);
  let min = Infinity;
  let max = -Infinity;
  let missing = 0;
  for (let n = 0; n < values.length; n++) {
    const value = values[n];
    if (value !== value) missing++;
    else {
      if (value < min) min = value;
      if (value > max) max = value;
    }
  }
  return { values, ...frameGrid(description), min, max, missing };
}

/**
 * One time step in bands of levels (see tools/formats/index.js): only those levels are read,
 * so a worker holds a band, not a frame. WRF frames (small, interpolated per column) come whole.
 */
export async function readFrameBands(frame, options, onBand) {
  const { description, t } = frame;
  const nc = await openedFile(description);
  if (description.wrf) onBand(readWrfFrame(nc, description, t), 0, description.grid.dimensions[2]);
  else readCfBands(nc, description, t, onBand);
  return frameGrid(description);
}

function frameGrid(description) {
  const { dimensions, spacing, origin } = description.grid;
  const points = dimensions[0] * dimensions[1] * dimensions[2];
  return {
    grid: { dimensions, spacing, origin, coordinates: 'netcdf' },
    points,
    bytes: points * 4,
  };
}

export function close(files) {
  for (const nc of files) nc.close();
}
