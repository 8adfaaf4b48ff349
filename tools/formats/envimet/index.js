// ENVI-met output (v4 and later): an EDX header (XML-like text: the grid, its spacing per cell,
// the variable names, the model's date and time) and, beside it under the same name, an EDT body
// of little-endian float32: each variable in turn, nx × ny × nz values, x fastest, then y, then
// z from the ground. One file pair per output time; -999 marks cells without data (buildings,
// soil). The vertical spacing is per layer (telescoping grids), so the levels travel as layer
// centres in metres (src/shared/levels.js).
import fs from 'node:fs';
import path from 'node:path';
import { InputError } from '../../support/InputError.js';
import { printablePath } from '../../io/printable.js';

export const name = 'envimet';
export const describes = 'ENVI-met output (an EDX header with its EDT body) as FILE.EDX:NAME';

/** ENVI-met's value for "no data" in an EDT body. */
const NO_DATA = -999;

export function detect(head) {
  const text = head.toString('latin1').replace(/^\uFEFF|^\u00EF\u00BB\u00BF/, '');
  return /^\s*<ENVI-MET_Datafile>/i.test(text) ? 'bytes' : null;
}

/** The EDX headers of one --var, one per output time, in time order. */
export async function open(files) {
  const headers = files.map(readHeader);
  headers.sort((a, b) => a.epochMs - b.epochMs);
  for (const header of headers.slice(1)) sameGrid(headers[0], header);
  return headers;
}

export function variables(headers) {
  const { dimensions } = headers[0];
  return headers[0].variables.map((variable) => ({
    name: variable.name,
    dimensions: ['z', 'y', 'x'],
    shape: [...dimensions].reverse(),
    units: variable.units,
  }));
}

export function metadata(headers, variable) {
  const first = headers[0];
  const index = variableIndex(first, variable);
  const { dimensions, spacing, origin, levels } = first;
  const start = first.epochMs;
  return {
    label: `${headers.length} ENVI-met file(s): ${first.variables[index].name}`,
    frames: headers.map((header) => ({
      kind: name,
      file: header.body,
      offset: index * header.cells * 4,
      dimensions,
      spacing,
      origin,
    })),
    units: first.variables[index].units,
    longName: first.variables[index].name,
    grid: { dimensions, spacing, origin, crs: null, levels },
    times: Number.isFinite(start) ? headers.map((header) => (header.epochMs - start) / 1000) : null,
    startTime: Number.isFinite(start) ? new Date(start).toISOString() : null,
    notes: first.notes,
  };
}

/** A frame is one output time: its EDT body. */
export function label(frame) {
  return printablePath(frame.file);
}

/** One variable of one EDT body, read at its offset: nothing else of the file is loaded. */
export async function readFrame(frame) {
  const [nx, ny, nz] = frame.dimensions;
  const count = nx * ny * nz;
  const values = new Float32Array(count);
  const fd = fs.openSync(frame.file, 'r');
  try {
    const bytes = new Uint8Array(values.buffer);
    const read = fs.readSync(fd, bytes, 0, bytes.length, frame.offset);
    if (read !== bytes.length)
      throw new InputError(
        `${frame.file}: ends after ${frame.offset + read} bytes, but its EDX header needs ` +
          `${frame.offset + bytes.length} for this variable; the EDT file is truncated`,
      );
  } finally {
    fs.closeSync(fd);
  }
  if (new Uint8Array(new Uint16Array([1]).buffer)[0] !== 1) swapBytes(values);
  let min = Infinity;
  let max = -Infinity;
  let missing = 0;
  for (let n = 0; n < count; n++) {
    const value = values[n];
    if (value === NO_DATA || !Number.isFinite(value)) {
      values[n] = NaN;
      missing++;
    } else {
      if (value < min) min = value;
      if (value > max) max = value;
    }
  }
  return {
    values,
    grid: { dimensions: frame.dimensions, spacing: frame.spacing, origin: frame.origin },
    points: count,
    bytes: count * 4,
    min,
    max,
    missing,
  };
}

export function close() {}

/** The fields of an EDX header that Canyon needs, checked, with the EDT body beside it. */
export function readHeader(file) {
  const text = fs.readFileSync(file).toString('latin1');
  const field = (tag, required = true) => {
    const match = new RegExp(`<${tag}>([\\s\\S]*?)</${tag}>`, 'i').exec(text);
    if (!match && required)
      throw new InputError(`${file}: the EDX header has no <${tag}>; is it an ENVI-met output?`);
    return match ? match[1].trim() : null;
  };
  const count = (tag) => {
    const value = Number(field(tag));
    if (!Number.isInteger(value) || value < 1 || value > 100000)
      throw new InputError(`${file}: <${tag}> is "${field(tag)}", not a count of cells`);
    return value;
  };
  if (Number(field('data_spatial_dim')) !== 3)
    throw new InputError(
      `${file}: a ${field('data_spatial_dim')}-D ENVI-met file; Canyon reads 3-D atmosphere output`,
    );
  const dimensions = ['nr_xdata', 'nr_ydata', 'nr_zdata'].map(count);
  const [dx, dy, dz] = ['spacing_x', 'spacing_y', 'spacing_z'].map((tag, axis) =>
    spacingList(file, tag, field(tag), dimensions[axis]),
  );
  const even = (list, tag) => {
    if (list.some((value) => Math.abs(value - list[0]) > 1e-4 * list[0]))
      throw new InputError(
        `${file}: <${tag}> is uneven; Canyon reads grids evenly spaced in x and y`,
      );
    return list[0];
  };
  const variables = splitNames(field('name_variables'));
  const declared = Number(field('nr_variables'));
  if (variables.length !== declared)
    throw new InputError(
      `${file}: <nr_variables> is ${declared} but <name_variables> lists ${variables.length}`,
    );
  if (Number(field('Data_per_variable', false) ?? 1) !== 1)
    throw new InputError(
      `${file}: <Data_per_variable> is not 1 (facade data); Canyon reads one value per cell`,
    );
  const cells = dimensions[0] * dimensions[1] * dimensions[2];
  const body = bodyOf(file, cells * variables.length * 4);
  const levels = layerCentres(dz);
  const rotation = Number(field('model_rotation', false) ?? 0);
  return {
    file,
    body,
    cells,
    dimensions,
    spacing: [even(dx, 'spacing_x'), even(dy, 'spacing_y'), levels.top / dimensions[2]],
    origin: [
      Number(field('location_georef_x', false) ?? 0) || 0,
      Number(field('location_georef_y', false) ?? 0) || 0,
      0,
    ],
    levels: levels.centres,
    variables,
    epochMs: modelTime(field('simulation_date', false), field('simulation_time', false)),
    notes: rotation
      ? [
          `${file}: the model grid is rotated by ${rotation}° (model_rotation); Canyon does not rotate it yet`,
        ]
      : [],
  };
}

function spacingList(file, tag, text, expected) {
  const values = text.split(',').map((part) => Number(part.trim()));
  if (values.length !== expected || !values.every((value) => Number.isFinite(value) && value > 0))
    throw new InputError(
      `${file}: <${tag}> must hold ${expected} sizes > 0 in metres, one per cell`,
    );
  return values;
}

/** "Air Temperature (°C)" → { name, units: "°C" }; names are split at the commas between them. */
function splitNames(text) {
  return text
    .split(',')
    .map((part) => part.trim())
    .filter(Boolean)
    .map((label) => {
      const units = /\(([^()]*)\)\s*$/.exec(label)?.[1].trim();
      return { name: label, short: label.replace(/\s*\([^()]*\)\s*$/, ''), units: units || null };
    });
}

function variableIndex(header, wanted) {
  const plain = (text) => text.toLowerCase().replace(/\s+/g, ' ').trim();
  let index = header.variables.findIndex((variable) => plain(variable.name) === plain(wanted));
  if (index < 0)
    index = header.variables.findIndex((variable) => plain(variable.short) === plain(wanted));
  if (index < 0)
    throw new InputError(
      `${header.file}: no variable "${wanted}"; it has ${header.variables.map((v) => `"${v.short}"`).join(', ')} ` +
        '(name one as FILE:NAME, with or without its units)',
    );
  return index;
}

/** The EDT file beside an EDX, as large as the header says. */
function bodyOf(file, bytes) {
  const base = file.replace(/\.edx$/i, '');
  const body = ['.EDT', '.edt']
    .map((extension) => base + extension)
    .find((candidate) => fs.existsSync(candidate));
  if (!body)
    throw new InputError(
      `${file}: its data file ${path.basename(base)}.EDT is not beside it; copy both files of the output`,
    );
  const size = fs.statSync(body).size;
  if (size < bytes)
    throw new InputError(
      `${body}: holds ${size} bytes, but its EDX header describes ${bytes}; the EDT file is truncated`,
    );
  return body;
}

/** Layer centres above the ground from the layer sizes, and the top face. */
function layerCentres(sizes) {
  const centres = [];
  let face = 0;
  for (const size of sizes) {
    centres.push(face + size / 2);
    face += size;
  }
  return { centres, top: face };
}

/** "23.06.2015" and "08:00:01" (the model's clock; ENVI-met names no time zone): ms, or NaN. */
function modelTime(date, time) {
  const day = /^(\d{1,2})\.(\d{1,2})\.(\d{4})$/.exec(date ?? '');
  const clock = /^(\d{1,2}):(\d{2}):(\d{2})$/.exec(time ?? '');
  if (!day || !clock) return NaN;
  return Date.UTC(+day[3], +day[2] - 1, +day[1], +clock[1], +clock[2], +clock[3]);
}

function sameGrid(first, other) {
  const same =
    JSON.stringify([first.dimensions, first.spacing, first.levels]) ===
    JSON.stringify([other.dimensions, other.spacing, other.levels]);
  if (!same)
    throw new InputError(
      `${other.file}: its grid (${other.dimensions.join('×')}) differs from ${first.file} ` +
        `(${first.dimensions.join('×')}); the files of one --var must come from one model area`,
    );
}

function swapBytes(values) {
  const view = new DataView(values.buffer);
  for (let n = 0; n < values.length; n++) values[n] = view.getFloat32(4 * n, true);
}
