// Interprets one NetCDF variable the CF way (and the WRF and PALM ways, which are not CF): its
// axes (cfAxes.js), packing (scale_factor, add_offset), fill and valid ranges, staggered faces
// averaged onto the mass grid's cells from the valid ones, the grid's place (cfGeoreference.js)
// and the time axis in seconds. A description is plain data, so worker threads can read frames
// from it.
import { InputError } from '../../support/InputError.js';
import { levelFaces } from '../../../src/shared/levels.js';
import { axisOfDimension, axisSampling, massDimensions, recordDimensionOf } from './cfAxes.js';
import { georeference } from './cfGeoreference.js';
import { timeAxisSeconds } from './cfTime.js';
import { checkDeclaredGrid } from '../../convert/conversionLimits.js';
import { printablePath } from '../../io/printable.js';

/**
 * @param {import('./netcdfFile.js').NetcdfFile} nc
 * @param {string} name the variable
 * @param {{ missing?: number }} options
 */
export function describeCfVariable(nc, name, options = {}) {
  const variable = gridVariable(nc, name);
  const positions = { t: null, z: null, y: null, x: null };
  const squeezed = [];
  variable.dimensions.forEach((dimension, position) => {
    const axis = axisOfDimension(nc, dimension, recordDimensionOf(nc));
    if (axis && positions[axis] === null) positions[axis] = position;
    else if (variable.shape[position] === 1) squeezed.push(position);
    else {
      throw new InputError(
        `${printablePath(nc.file)}: variable "${printablePath(name)}": cannot tell which axis dimension "${dimension}" ` +
          `(${variable.shape[position]}) is, or it repeats an axis; ` +
          `Canyon reads (time, z, y, x) variables with CF axis or standard_name attributes`,
      );
    }
  });
  if (positions.x === null || positions.y === null) {
    throw new InputError(
      `${printablePath(nc.file)}: variable "${printablePath(name)}" has ${variable.dimensions.length} dimension(s) ` +
        `(${variable.dimensions.join(', ') || 'none'}); Canyon needs 2 to 4: (time,) (z,) y, x`,
    );
  }
  checkDeclaredShape(nc, variable, positions);
  const mass = massDimensions(nc);
  const axes = {};
  for (const axis of ['x', 'y', 'z']) {
    const position = positions[axis];
    axes[axis] =
      position === null
        ? { cells: null, lower: [0], upper: [0], staggered: null }
        : axisSampling(nc, axis, variable.dimensions[position], mass[axis]);
  }
  const frames = positions.t === null ? 1 : variable.shape[positions.t];
  if (frames === 0)
    throw new InputError(
      `${printablePath(nc.file)}: variable "${printablePath(name)}" has no time steps`,
    );
  const { grid, notes } = gridOfAxes(nc, variable, axes);
  const time = timeAxisSeconds(
    nc,
    positions.t === null ? null : variable.dimensions[positions.t],
    frames,
  );
  return {
    file: nc.file,
    format: nc.format,
    variable: name,
    units: variable.attributes.units !== undefined ? String(variable.attributes.units) : null,
    longName:
      String(variable.attributes.long_name ?? variable.attributes.description ?? '') || null,
    shape: variable.shape,
    positions,
    squeezed,
    staggered: Object.fromEntries(['x', 'y', 'z'].map((axis) => [axis, axes[axis].staggered])),
    samples: Object.fromEntries(
      ['x', 'y', 'z'].map((axis) => [axis, { lower: axes[axis].lower, upper: axes[axis].upper }]),
    ),
    frames,
    grid,
    notes,
    packing: packingOf(variable.attributes, options),
    times: time.seconds,
    startTime: time.start,
    firstTime: time.first,
  };
}

/**
 * Refuses, from the header alone and before any coordinate or frame is read, a variable whose
 * grid is beyond the dataset contract's limits: each axis holds at least its length less one
 * cells (one less where it is staggered or a ghost level is dropped).
 */
function checkDeclaredShape(nc, variable, positions) {
  const lengths = ['x', 'y', 'z'].map((axis) =>
    positions[axis] === null ? 1 : variable.shape[positions[axis]],
  );
  const declared = variable.dimensions.map((name, n) => `${name} ${variable.shape[n]}`);
  checkDeclaredGrid(
    `${printablePath(nc.file)}: variable "${printablePath(variable.name)}" (${declared.join(', ')})`,
    lengths.map((n) => Math.max(1, n - 1)),
    `${lengths.join('×')} points`,
  );
}

/** The named variable, if it holds numbers; else an error listing what the file has. */
function gridVariable(nc, name) {
  const variable = nc.variables.get(name);
  if (!variable) {
    const candidates = [...nc.variables.values()]
      .filter((v) => v.dimensions.length >= 2 && v.type !== 'char')
      .map((v) => `${v.name}(${v.dimensions.join(',')})`);
    throw new InputError(
      `${printablePath(nc.file)}: no variable "${printablePath(name)}"; the file has ${candidates.join(', ') || 'no gridded variables'}`,
    );
  }
  if (variable.type === 'char' || typeof variable.type !== 'string') {
    throw new InputError(
      `${printablePath(nc.file)}: variable "${printablePath(name)}" is text, not numbers`,
    );
  }
  return variable;
}

function packingOf(attributes, options) {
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
  return {
    scale: Number(attributes.scale_factor ?? 1),
    offset: Number(attributes.add_offset ?? 0),
    fills,
    validMin,
    validMax,
    missing: options.missing ?? -1e34,
  };
}

/**
 * Grid dimensions, spacing and origin from the axes' cells (or WRF's DX/DY), PALM's origin added,
 * the CRS and PALM's rotation; and what the log should say about it (a dropped ghost level).
 */
function gridOfAxes(nc, variable, axes) {
  const cells = ['x', 'y', 'z'].map((axis) => axes[axis].cells);
  const dimensions = cells.map((axis) => axis?.indices.length ?? 1);
  const place = georeference(nc, variable, cells);
  const notes = [...place.notes];
  const spacing = cells.map((axis) => axis?.spacing ?? null);
  const origin = cells.map((axis, a) =>
    axis?.origin === null || axis?.origin === undefined ? null : axis.origin + place.offset[a],
  );
  const z = cells[2];
  if (z?.ghost !== null && z?.ghost !== undefined) {
    notes.push(
      `${printablePath(nc.file)}: ${z.dimension} level ${z.ghost} ${z.units} lies at the lowest face, below ` +
        "the first cell (the model's ghost level, below the surface); dropped, " +
        (z.spacing === null ? `${z.levels.length} levels kept` : `dz ${z.spacing}`),
    );
  }
  let crs = place.crs;
  const degrees =
    /^degrees?/i.test(cells[0]?.units ?? '') && /^degrees?/i.test(cells[1]?.units ?? '');
  if (degrees) crs = 'EPSG:4326';
  const dx = Number(nc.attributes.DX);
  const dy = Number(nc.attributes.DY);
  if (spacing[0] === null && Number.isFinite(dx) && dx > 0) [spacing[0], origin[0]] = [dx, 0];
  if (spacing[1] === null && Number.isFinite(dy) && dy > 0) [spacing[1], origin[1]] = [dy, 0];
  // heights in metres are drawn at their heights (the box the top face tall, dz its mean);
  // other levels (pressure, eta) are kept for reference, drawn evenly
  let levels = z?.levels ? { values: z.levels, units: z.units } : null;
  if (z?.heights && z.heights[0] > 0) {
    levels = z.heights;
    spacing[2] = levelFaces(levels).at(-1) / levels.length;
  }
  const grid = { dimensions, spacing, origin, crs, levels };
  if (place.rotation !== null) grid.rotation = place.rotation;
  return { grid, notes };
}

/**
 * Reads time step `t` of a described variable into voxel order (i + nx * (j + ny * k)), unpacked,
 * destaggered and flipped, with NaN for missing values.
 */
export function readCfFrame(nc, description, t) {
  return readCfLevels(nc, description, t, 0, description.grid.dimensions[2]);
}

/**
 * Calls `onBand(values, k0, k1)` for the levels of time step `t` in bands of about `bandBytes`
 * (float32): values are levels k0 … k1 - 1 as readCfFrame gives them, read from the file alone
 * (with the faces a staggered level needs). A band's array is reused by the next band of its
 * size.
 */
export function readCfBands(nc, description, t, onBand, bandBytes = 4 * 2 ** 20) {
  const [nx, ny, nz] = description.grid.dimensions;
  const { positions } = description;
  // a compressed axis is read a chunk at a time: bands that cut chunks would inflate them twice
  const chunk =
    positions.z === null ? 1 : (nc.chunkLength?.(description.variable, positions.z) ?? 1);
  const levels = Math.max(1, Math.floor(bandBytes / (4 * nx * ny)));
  const step = chunk > 1 ? Math.max(1, Math.round(levels / chunk)) * chunk : levels;
  let out = null;
  for (let k0 = 0; k0 < nz; k0 += step) {
    const k1 = Math.min(nz, k0 + step);
    if (out?.length !== nx * ny * (k1 - k0)) out = new Float32Array(nx * ny * (k1 - k0));
    onBand(readCfLevels(nc, description, t, k0, k1, out), k0, k1);
  }
}

/**
 * Levels k0 … k1 - 1 of time step `t`, as readCfFrame reads them, from those levels' bytes (into
 * `out` when given).
 */
export function readCfLevels(nc, description, t, k0, k1, out = null) {
  const { positions, shape, staggered, samples, packing, squeezed } = description;
  const fixed = {};
  if (positions.t !== null) fixed[positions.t] = t;
  for (const position of squeezed) fixed[position] = 0;
  // the file's z indices these levels take (a flipped axis runs down, a staggered one has faces)
  const ranges = {};
  const zSamples = { lower: samples.z.lower.slice(k0, k1), upper: samples.z.upper.slice(k0, k1) };
  let zFirst = 0;
  if (positions.z !== null) {
    const used = [...zSamples.lower, ...zSamples.upper].filter((index) => index >= 0);
    zFirst = used.length > 0 ? Math.min(...used) : 0;
    const zEnd = used.length > 0 ? Math.max(...used) + 1 : 1;
    ranges[positions.z] = [zFirst, zEnd];
    const shift = (index) => (index >= 0 ? index - zFirst : index);
    zSamples.lower = zSamples.lower.map(shift);
    zSamples.upper = zSamples.upper.map(shift);
  }
  const raw = nc.read(description.variable, fixed, ranges);
  // the remaining axes in file order, with their C-order strides (z cut to its range)
  const length = (position) =>
    position in ranges ? ranges[position][1] - ranges[position][0] : shape[position];
  const kept = shape.map((_, position) => position).filter((position) => !(position in fixed));
  const stride = {};
  let step = 1;
  for (let n = kept.length - 1; n >= 0; n--) {
    stride[kept[n]] = step;
    step *= length(kept[n]);
  }
  const axisStride = (axis) => (positions[axis] === null ? 0 : stride[positions[axis]]);
  const [nx, ny] = description.grid.dimensions;
  const nz = k1 - k0;
  out ??= new Float32Array(nx * ny * nz);
  const { scale, offset, fills, validMin, validMax, missing } = packing;
  const unpack = (value) => {
    if (value !== value || fills.includes(value) || value < validMin || value > validMax)
      return NaN;
    const physical = value * scale + offset;
    return physical <= -1e30 || physical === missing ? NaN : physical;
  };
  const xs = faceOffsets(samples.x, axisStride('x'));
  const ys = faceOffsets(samples.y, axisStride('y'));
  const zs = faceOffsets(zSamples, axisStride('z'));
  const destagger = staggered.x || staggered.y || staggered.z;
  for (let k = 0; k < nz; k++) {
    for (let j = 0; j < ny; j++) {
      let target = nx * (j + ny * k);
      if (!destagger) {
        const row = ys.offsets[2 * j] + zs.offsets[2 * k];
        for (let i = 0; i < nx; i++) out[target++] = unpack(raw[row + xs.offsets[2 * i]]);
        continue;
      }
      for (let i = 0; i < nx; i++) {
        // a cell centre between faces: the mean of the valid ones (NaN when none is)
        let sum = 0;
        let count = 0;
        for (let c = 0; c < zs.counts[k]; c++) {
          for (let b = 0; b < ys.counts[j]; b++) {
            const row = zs.offsets[2 * k + c] + ys.offsets[2 * j + b];
            for (let a = 0; a < xs.counts[i]; a++) {
              const value = unpack(raw[row + xs.offsets[2 * i + a]]);
              if (value === value) {
                sum += value;
                count++;
              }
            }
          }
        }
        out[target++] = count > 0 ? sum / count : NaN;
      }
    }
  }
  return out;
}

/**
 * Per cell n, the offsets (index × stride) of the one or two file points averaged for it:
 * offsets[2n], offsets[2n + 1], of which counts[n] are used (typed arrays: the read loop is hot).
 */
function faceOffsets({ lower, upper }, stride) {
  const offsets = new Int32Array(2 * lower.length);
  const counts = new Uint8Array(lower.length);
  lower.forEach((low, n) => {
    for (const index of low === upper[n] ? [low] : [low, upper[n]]) {
      if (index >= 0) offsets[2 * n + counts[n]++] = index * stride;
    }
  });
  return { offsets, counts };
}
