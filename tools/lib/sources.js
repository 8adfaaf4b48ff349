// What a `--var NAME=SOURCE` names: a glob of EULAG text dumps (one file per time step), a glob of
// Z-slice PNGs (one folder per time step), or FILE.nc:VARIABLE. Resolving happens once in the main
// thread; reading a frame happens in a worker, from the plain description made here.
import fs from 'node:fs';
import path from 'node:path';
import { globSync } from 'tinyglobby';
import { InputError } from './InputError.js';
import { openNetcdf } from './netcdfFile.js';
import { describeCfVariable, readCfFrame } from './cfVariable.js';
import { eulagWorkspace, readEulagDump } from './eulagDump.js';
import { readSliceStack } from './sliceStack.js';

const naturalOrder = new Intl.Collator('en', { numeric: true, sensitivity: 'base' }).compare;
const NETCDF = /^(.*\.(?:nc|nc3|nc4|cdf|netcdf|h5|hdf5))(?::(.*))?$/i;

/**
 * @param {string} name the variable's name in the dataset
 * @param {string} spec what follows NAME= in --var
 * @returns {Promise<{ name: string, kind: 'eulag' | 'slices' | 'netcdf', frames: any[], netcdf?: object, label: string }>}
 */
export async function resolveSource(name, spec, options = {}) {
  const netcdf = NETCDF.exec(spec);
  if (netcdf) {
    const [, file, variable] = netcdf;
    const nc = await openNetcdf(file);
    try {
      if (!variable) {
        const names = [...nc.variables.values()].filter(
          (v) => v.dimensions.length >= 2 && v.type !== 'char',
        );
        throw new InputError(
          `--var ${name}=${spec}: name the NetCDF variable as FILE:VARIABLE; ${file} has ` +
            names.map((v) => v.name).join(', '),
        );
      }
      const description = describeCfVariable(nc, variable, options);
      return {
        name,
        kind: 'netcdf',
        label: `${file}:${variable}`,
        netcdf: description,
        frames: Array.from({ length: description.frames }, (_, t) => ({
          kind: 'netcdf',
          description,
          t,
        })),
      };
    } finally {
      nc.close();
    }
  }
  // paths stay as the user wrote them: absolute for an absolute glob, relative otherwise
  const files = globSync(spec, {
    absolute: path.isAbsolute(spec),
    onlyFiles: true,
    expandDirectories: false,
  }).sort(naturalOrder);
  if (files.length === 0) {
    if (fs.existsSync(spec) && fs.statSync(spec).isDirectory()) {
      throw new InputError(
        `--var ${name}=${spec}: is a folder; give a glob of its files, e.g. '${spec}/*.png'`,
      );
    }
    throw new InputError(
      `--var ${name}=${spec}: no file matches; quote the glob so the shell leaves it alone`,
    );
  }
  const pngs = files.filter((file) => /\.png$/i.test(file));
  if (pngs.length > 0 && pngs.length !== files.length) {
    throw new InputError(
      `--var ${name}=${spec}: matches both PNG slices and other files; narrow the glob`,
    );
  }
  if (pngs.length > 0) {
    // one folder is one time step; folders and slices in natural order
    const folders = new Map();
    for (const file of pngs) {
      const folder = path.dirname(file);
      if (!folders.has(folder)) folders.set(folder, []);
      folders.get(folder).push(file);
    }
    const stacks = [...folders.keys()].sort(naturalOrder).map((folder) => folders.get(folder));
    const levels = stacks[0].length;
    stacks.forEach((stack) => {
      if (stack.length !== levels) {
        throw new InputError(
          `${path.dirname(stack[0])}: has ${stack.length} slices but ${path.dirname(stacks[0][0])} ` +
            `has ${levels}; every time step needs the same levels`,
        );
      }
    });
    return {
      name,
      kind: 'slices',
      label: `${pngs.length} PNG slices in ${stacks.length} folder(s)`,
      frames: stacks.map((stack) => ({ kind: 'slices', files: stack })),
    };
  }
  return {
    name,
    kind: 'eulag',
    label: `${files.length} text dump(s)`,
    frames: files.map((file) => ({ kind: 'eulag', file })),
  };
}

const openFiles = new Map();
let workspace = null;

/**
 * Reads one frame (in a worker): values in voxel order with NaN for missing, and its grid. The
 * values may live in a buffer reused by the next call.
 */
export async function readFrame(frame, options) {
  if (frame.kind === 'eulag') {
    workspace ??= eulagWorkspace();
    return readEulagDump(frame.file, { missing: options.missing }, workspace);
  }
  if (frame.kind === 'slices') {
    if (!options.greyRange) {
      throw new InputError(
        `${frame.files[0]}: grey slices need the values grey 0 and 255 stand for: --range ${options.name}=LO:HI`,
      );
    }
    return readSliceStack(frame.files, options.greyRange);
  }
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
