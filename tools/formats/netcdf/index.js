// NetCDF-3 (CDF-1, CDF-2) and NetCDF-4 (HDF5) files, the CF, WRF, PALM and DALES ways: one file
// per --var, FILE:VARIABLE, every time step of the variable a frame.
import { InputError } from '../../lib/InputError.js';
import { openNetcdf } from './netcdfFile.js';
import { describeCfVariable, readCfFrame } from './cfVariable.js';

export const name = 'netcdf';
export const misnamed = /\.(nc|nc3|nc4|cdf|netcdf|h5|hdf5)$/i;

const HDF5 = [0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a];

export function detect(head) {
  const classic = head.length >= 4 && head.toString('latin1', 0, 3) === 'CDF';
  if (classic && [1, 2, 5].includes(head[3])) return 'bytes';
  return HDF5.every((byte, n) => head[n] === byte) ? 'bytes' : null;
}

export async function open(files, context) {
  if (files.length > 1) {
    throw new InputError(
      `--var ${context.name}=${context.spec}: matches ${files.length} NetCDF files; a series of ` +
        `files is not read yet: give one FILE:VARIABLE (${files[0]}:VARIABLE)`,
    );
  }
  return openNetcdf(files[0]);
}

/** The variables a --var may name: numbers on two or more dimensions. */
export function variables(nc) {
  return (
    [...nc.variables.values()]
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
  );
}

export function metadata(nc, variable, options) {
  const description = describeCfVariable(nc, variable, options);
  return {
    label: `${nc.file}:${variable}`,
    frames: Array.from({ length: description.frames }, (_, t) => ({ kind: name, description, t })),
    units: description.units,
    longName: description.longName,
    grid: description.grid,
    times: description.times,
    startTime: description.startTime,
    notes: description.notes,
    description,
  };
}

const openFiles = new Map();

/** One time step; the file stays open in this worker for its next frames. */
export async function readFrame(frame) {
  const { description, t } = frame;
  let nc = openFiles.get(description.file);
  if (!nc) {
    nc = await openNetcdf(description.file);
    openFiles.set(description.file, nc);
  }
  const values = readCfFrame(nc, description, t);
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
  const { dimensions, spacing, origin } = description.grid;
  return {
    values,
    grid: { dimensions, spacing, origin, coordinates: 'netcdf' },
    points: values.length,
    bytes: values.length * 4,
    min,
    max,
    missing,
  };
}

export function close(nc) {
  nc.close();
}
