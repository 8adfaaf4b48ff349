// Reads an EULAG-style text dump: one point per line, `x y z value`, separated by spaces, tabs or
// commas, numbers with Fortran exponents (E or D), in any line order, coordinates either cell
// centres in metres or grid indices. The file is streamed in fixed-size chunks and parsed as
// bytes; memory holds the points (10 bytes each) and the grid, never the text.
import fs from 'node:fs';
import { InputError } from '../../support/InputError.js';
import { latticeIndex, regularAxis } from '../../convert/regularAxis.js';
import { looksBinary, printable } from '../../io/printable.js';

const CHUNK_BYTES = 4 << 20;
const MISSING_THRESHOLD = -1e30;
const MAX_AXIS_VALUES = 65535;
// a lattice with more cells than this many times the points read is not a dump's grid: refused
// from the counts, before its arrays are allocated (a 14 KB file claiming 1000³ cells)
const MAX_CELLS_PER_POINT = 8;
const SPARE_CELLS = 4096;
const UTF8_BOM = [0xef, 0xbb, 0xbf];

const SPACE = 32;
const TAB = 9;
const COMMA = 44;
const CR = 13;
const LF = 10;
const HASH = 35;
const BANG = 33;
const PLUS = 43;
const MINUS = 45;
const DOT = 46;
const ZERO = 48;
const NINE = 57;

const POWERS_OF_TEN = Array.from({ length: 309 }, (_, n) => Number(`1e${n}`));

/**
 * Buffers that one reader reuses from file to file: a worker converting many frames keeps its
 * memory flat instead of leaving each frame's arrays to the garbage collector.
 */
export function eulagWorkspace() {
  return {
    buffer: Buffer.allocUnsafe(CHUNK_BYTES),
    store: new PointStore(1 << 16),
    values: null,
    filled: null,
  };
}

/**
 * @param {string} file
 * @param {{ missing?: number }} options a value that marks missing points besides <= -1e30 and NaN
 * @param {ReturnType<typeof eulagWorkspace>} workspace reused buffers; the values returned live
 *   in it until the next call
 * @returns {{ values: Float32Array, grid: object, points: number, bytes: number, min: number, max: number, missing: number }}
 *   values in voxel order (i + nx * (j + ny * k)), NaN where missing
 */
export function readEulagDump(file, options = {}, workspace = eulagWorkspace()) {
  const points = parsePoints(file, options.missing ?? -1e34, workspace);
  return assembleGrid(file, points, workspace);
}

/** Streams the file and collects each point's provisional axis indices and value. */
function parsePoints(file, missingValue, workspace) {
  const fd = openDump(file);
  try {
    const bytes = fs.fstatSync(fd).size;
    if (bytes === 0)
      throw new InputError(`${file}: the file is empty; expected lines "x y z value"`);
    const axes = [new AxisValues(), new AxisValues(), new AxisValues()];
    const { store, buffer } = workspace;
    store.count = 0;
    // what the parse carries from line to line and chunk to chunk
    const reading = {
      file,
      missingValue,
      buffer,
      store,
      axes,
      numbers: new Float64Array(4),
      line: 1,
    };
    readChunks(fd, bytes, reading);
    if (store.count === 0) {
      throw new InputError(`${file}: no data lines; expected lines "x y z value"`);
    }
    return { axes, store, bytes };
  } finally {
    fs.closeSync(fd);
  }
}

/** The dump's file descriptor; a file that cannot be opened is said so, with its error code. */
function openDump(file) {
  try {
    return fs.openSync(file, 'r');
  } catch (error) {
    throw new InputError(`${file}: cannot open (${error.code}); check the path of --var`);
  }
}

/**
 * Reads the file a chunk at a time into the reused buffer, parsing its complete lines; the
 * partial line at a chunk's end is carried to the start of the next.
 */
function readChunks(fd, bytes, reading) {
  const { file, buffer, store } = reading;
  let estimated = false;
  let carried = 0;
  let offset = 0;
  for (;;) {
    const read = fs.readSync(fd, buffer, carried, CHUNK_BYTES - carried, offset);
    offset += read;
    const end = carried + read;
    const last = read === 0;
    if (end === 0) break;
    // a last line without a newline: terminate it so that no stale byte is read as a digit
    if (last) buffer[end] = LF;
    const first = offset === read;
    // a NetCDF, HDF5 or other binary file named as a dump: said so from its first bytes
    if (first && looksBinary(buffer.subarray(0, Math.min(end, 4096)))) throw binaryFile(file);
    // a UTF-8 byte order mark (editors on Windows write one) is skipped
    const start = first && UTF8_BOM.every((byte, n) => buffer[n] === byte) ? 3 : 0;
    const p = parseLines(reading, start, end, last);
    if (last) break;
    if (!estimated && reading.line > 1) {
      // reserve for the whole file from the line length seen so far, to avoid regrowing
      store.reserve(Math.ceil((bytes / p) * (reading.line - 1) * 1.02) + 1024);
      estimated = true;
    }
    carried = end - p;
    if (carried >= CHUNK_BYTES) {
      if (looksBinary(buffer.subarray(p, p + 4096))) throw binaryFile(file);
      throw new InputError(
        `${file}:${reading.line}: line longer than ${CHUNK_BYTES} bytes; is this a text dump?`,
      );
    }
    buffer.copyWithin(0, p, end);
  }
}

/**
 * Parses the complete lines of buffer[p, end) (at the end of the file, the last line may have
 * no newline) and returns where the first incomplete one starts.
 */
function parseLines(reading, p, end, last) {
  const { file, buffer, numbers } = reading;
  for (;;) {
    let lineEnd = buffer.indexOf(LF, p);
    if (lineEnd < 0 || lineEnd >= end) {
      if (!last) return p;
      lineEnd = end;
      if (p >= end) return p;
    }
    const count = parseFields(buffer, p, lineEnd, numbers);
    if (count === 4) addPoint(reading);
    else if (count !== 0) {
      throw malformedLine(file, reading.line, buffer.subarray(p, Math.min(lineEnd, p + 81)));
    }
    reading.line++;
    p = lineEnd + 1;
    if (lineEnd >= end) return p;
  }
}

/**
 * The numbers of the line buffer[p, lineEnd) into `numbers`: how many (0 for a blank line or a
 * comment), or -1 when the line is not numbers or holds more than 4.
 */
function parseFields(buffer, p, lineEnd, numbers) {
  let count = 0;
  let q = p;
  for (;;) {
    let c = buffer[q];
    while (q < lineEnd && isSeparator(c)) c = buffer[++q];
    if (q >= lineEnd) return count;
    if (count === 0 && (c === HASH || c === BANG)) return 0;
    if (count === 4) return -1;
    q = parseNumber(buffer, q, numbers, count);
    if (q < 0) return -1;
    if (q < lineEnd && !isSeparator(buffer[q])) return -1;
    count++;
  }
}

/** Whether a byte separates numbers: a space, a tab, a comma or a CR (of a CRLF). */
function isSeparator(c) {
  return c === SPACE || c === TAB || c === COMMA || c === CR;
}

/** Whether a byte is a sign ('+' or '-') to step over. */
function isSign(c) {
  return c === MINUS || c === PLUS;
}

/** The sign that a number's (or an exponent's) first byte gives: -1 for '-', else 1. */
function signOf(c) {
  return c === MINUS ? -1 : 1;
}

/**
 * One number at buffer[q] into numbers[at]: [+-] digits [. digits] [(e|E|d|D) [+-] digits], or
 * NaN, Inf, Infinity. Returns the position after it, or -1 when there is no number there.
 */
function parseNumber(buffer, q, numbers, at) {
  const sign = signOf(buffer[q]);
  if (isSign(buffer[q])) q++;
  let c = buffer[q];
  let mantissa = 0;
  let exponent = 0;
  let digits = 0;
  while (c >= ZERO && c <= NINE) {
    if (digits < 17) mantissa = mantissa * 10 + (c - ZERO);
    else exponent++;
    digits++;
    c = buffer[++q];
  }
  if (c === DOT) {
    c = buffer[++q];
    while (c >= ZERO && c <= NINE) {
      if (digits < 17) {
        mantissa = mantissa * 10 + (c - ZERO);
        exponent--;
      }
      digits++;
      c = buffer[++q];
    }
  }
  if (digits === 0) return parseWord(buffer, q, sign, numbers, at);
  const e = c | 32;
  if (e === 101 || e === 100) {
    q++;
    const exponentSign = signOf(buffer[q]);
    if (isSign(buffer[q])) q++;
    const first = q;
    let written = 0;
    for (c = buffer[q]; c >= ZERO && c <= NINE; c = buffer[++q])
      written = written * 10 + (c - ZERO);
    // an exponent needs digits
    if (q === first) return -1;
    exponent += exponentSign * written;
  }
  numbers[at] = scaled(mantissa, exponent) * sign;
  return q;
}

/** NaN, Inf or Infinity (any case) at buffer[q] into numbers[at]: the position after, or -1. */
function parseWord(buffer, q, sign, numbers, at) {
  if (matchesWord(buffer, q, 'nan')) {
    numbers[at] = NaN;
    return q + 3;
  }
  if (matchesWord(buffer, q, 'inf')) {
    // Fortran writes Inf or Infinity; the value becomes missing later (counted)
    numbers[at] = sign * Infinity;
    return q + (matchesWord(buffer, q, 'infinity') ? 8 : 3);
  }
  return -1;
}

/** mantissa × 10^exponent, from a table of exact powers (beyond them, infinity or a small step). */
function scaled(mantissa, exponent) {
  return exponent === 0
    ? mantissa
    : exponent > 0
      ? mantissa * (exponent < 309 ? POWERS_OF_TEN[exponent] : Infinity)
      : exponent > -309
        ? mantissa / POWERS_OF_TEN[-exponent]
        : mantissa / 1e300 / 10 ** (-exponent - 300);
}

/** The point just parsed (reading.numbers) into the store, as provisional axis indices. */
function addPoint(reading) {
  const { numbers, axes, file, line } = reading;
  let value = numbers[3];
  if (value <= MISSING_THRESHOLD || value === reading.missingValue) value = NaN;
  reading.store.push(
    axes[0].cachedIndexOf(numbers[0], line, file, 'x'),
    axes[1].cachedIndexOf(numbers[1], line, file, 'y'),
    axes[2].cachedIndexOf(numbers[2], line, file, 'z'),
    value,
  );
}

/** Places the points on the regular grid their coordinates span, checking it is complete. */
function assembleGrid(file, { axes, store, bytes }, workspace) {
  const lattices = axes.map((axis, a) => {
    const lattice = regularAxis(axis.values.subarray(0, axis.count));
    if (lattice.offLattice.length > 0) {
      const bad = lattice.offLattice[0];
      throw new InputError(
        `${file}:${axis.firstLines[bad]}: ${'xyz'[a]} = ${axis.values[bad]} is off the regular grid ` +
          `(${'xyz'[a]} from ${lattice.first} in steps of ${lattice.spacing}); ` +
          `${lattice.offLattice.length} such value(s); Canyon needs a regular grid`,
      );
    }
    return lattice;
  });
  const dimensions = lattices.map((lattice) => lattice.count);
  const [nx, ny] = dimensions;
  const cells = dimensions[0] * dimensions[1] * dimensions[2];
  if (cells > MAX_CELLS_PER_POINT * store.count + SPARE_CELLS)
    throw absurdLattice(file, axes, lattices, store.count);
  // provisional index (order of first appearance) -> lattice index, per axis
  const remap = axes.map((axis, a) => {
    const table = new Uint32Array(axis.count);
    for (let n = 0; n < axis.count; n++) table[n] = latticeIndex(lattices[a], axis.values[n]);
    return table;
  });
  checkDistinctOnLattice(file, axes, remap, lattices);
  if (workspace.values?.length !== cells) {
    workspace.values = new Float32Array(cells);
    workspace.filled = new Uint8Array(cells);
  }
  const { values, filled } = workspace;
  values.fill(NaN);
  filled.fill(0);
  const { ix, iy, iz, value } = store;
  let min = Infinity;
  let max = -Infinity;
  let missing = 0;
  const [rx, ry, rz] = remap;
  for (let n = 0; n < store.count; n++) {
    const cell = rx[ix[n]] + nx * (ry[iy[n]] + ny * rz[iz[n]]);
    if (filled[cell]) throw duplicateError(file, store, remap, nx, ny, n, cell, lattices);
    filled[cell] = 1;
    const v = value[n];
    values[cell] = v;
    if (v !== v) missing++;
    else {
      if (v < min) min = v;
      if (v > max) max = v;
    }
  }
  if (store.count < cells) {
    const first = filled.indexOf(0);
    const i = first % nx;
    const j = Math.floor(first / nx) % ny;
    const k = Math.floor(first / (nx * ny));
    const at = lattices.map((lattice, a) => lattice.first + [i, j, k][a] * lattice.spacing);
    throw new InputError(
      `${file}: the ${dimensions.join('×')} grid is incomplete: ${cells - store.count} of ${cells} ` +
        `points are missing (the first at x = ${at[0]}, y = ${at[1]}, z = ${at[2]}); ` +
        'write every point, with -1e34 for missing values',
    );
  }
  return { values, grid: describeGrid(lattices), points: store.count, bytes, min, max, missing };
}

/**
 * Grid description from the lattices: integer coordinates starting at 0 or 1 in steps of 1 on
 * every axis are indices; anything else is cell centres in metres.
 */
function describeGrid(lattices) {
  const indices = lattices.every(
    (lattice) =>
      (lattice.first === 0 || lattice.first === 1) &&
      (lattice.count === 1 || lattice.spacing === 1),
  );
  if (indices) {
    return {
      dimensions: lattices.map((lattice) => lattice.count),
      spacing: null,
      origin: null,
      coordinates: 'indices',
    };
  }
  const spacing = lattices.map((lattice) => lattice.spacing);
  // a single level (a 2D dump) takes the horizontal spacing
  for (let a = 0; a < 3; a++) if (lattices[a].count === 1) spacing[a] = spacing[0];
  return {
    dimensions: lattices.map((lattice) => lattice.count),
    spacing,
    origin: lattices.map((lattice, a) => lattice.first - spacing[a] / 2),
    coordinates: 'metres',
  };
}

/** A malformed line, quoted with its control bytes escaped (binary input is said to be so). */
function malformedLine(file, line, bytes) {
  if (looksBinary(bytes)) return binaryFile(file);
  const text = printable(bytes.toString('latin1').trimEnd());
  return new InputError(
    `${file}:${line}: expected 4 numbers "x y z value", found "${text}"; ` +
      'fix or remove the line (comments start with # or !)',
  );
}

function binaryFile(file) {
  return new InputError(
    `${file}: binary data, not a text dump of lines "x y z value"; ` +
      'for a NetCDF or HDF5 file give --var NAME=FILE.nc:VARIABLE (with a .nc or .h5 name)',
  );
}

/**
 * The lattice the coordinates span holds far more cells than the file has points: a stray
 * point far from the others (named, with its line), or a file that is not a whole grid.
 */
function absurdLattice(file, axes, lattices, points) {
  const cells = lattices.reduce((product, lattice) => product * lattice.count, 1);
  const shape = `${lattices.map((lattice) => lattice.count).join('×')} lattice (${cells} cells)`;
  return (
    strayError(file, axes, `this stray point makes the grid a ${shape} for the ${points} points`) ??
    new InputError(
      `${file}: the coordinates span a ${shape} but the file holds ${points} points; ` +
        'a dump must hold every point of a regular grid (write -1e34 for missing values)',
    )
  );
}

/** An error naming the first stray coordinate of any axis, or null when there is none. */
function strayError(file, axes, consequence) {
  for (let a = 0; a < 3; a++) {
    const stray = strayValue(axes[a]);
    if (!stray) continue;
    const name = 'xyz'[a];
    return new InputError(
      `${file}:${stray.line}: ${name} = ${stray.value} lies far from the other ${name} ` +
        `(${stray.low} to ${stray.high}); ${consequence}; fix or remove the line`,
    );
  }
  return null;
}

/**
 * At most 3 values of an axis cut off from at least 2 others by a gap over 4 times the others'
 * extent: the first of them (by line), or null.
 */
function strayValue(axis) {
  const order = Array.from(axis.values.subarray(0, axis.count), (value, n) => ({
    value,
    line: axis.firstLines[n],
  })).sort((p, q) => p.value - q.value);
  if (order.length < 3) return null;
  let gapAt = 0;
  for (let n = 1; n < order.length - 1; n++)
    if (order[n + 1].value - order[n].value > order[gapAt + 1].value - order[gapAt].value)
      gapAt = n;
  const low = order.slice(0, gapAt + 1);
  const high = order.slice(gapAt + 1);
  const [strays, rest] = low.length <= high.length ? [low, high] : [high, low];
  const gap = order[gapAt + 1].value - order[gapAt].value;
  const extent = rest.at(-1).value - rest[0].value;
  if (strays.length > 3 || rest.length < 2 || !(gap > 4 * extent)) return null;
  const first = strays.reduce((p, q) => (q.line < p.line ? q : p));
  return { ...first, low: rest[0].value, high: rest.at(-1).value };
}

/**
 * Distinct values of an axis that fall on one lattice point: the lattice's step is too coarse
 * for them (a stray value far away made it so), which would otherwise read as duplicate points.
 */
function checkDistinctOnLattice(file, axes, remap, lattices) {
  for (let a = 0; a < 3; a++) {
    const seen = new Map();
    for (let n = 0; n < axes[a].count; n++) {
      const other = seen.get(remap[a][n]);
      if (other === undefined) {
        seen.set(remap[a][n], n);
        continue;
      }
      const name = 'xyz'[a];
      throw (
        strayError(file, axes, `the grid cannot hold it and the others on one regular lattice`) ??
        new InputError(
          `${file}:${axes[a].firstLines[n]}: ${name} = ${axes[a].values[n]} and ${name} = ` +
            `${axes[a].values[other]} fall on one point of the lattice (${name} from ` +
            `${lattices[a].first} in steps of ${lattices[a].spacing}); Canyon needs a regular grid`,
        )
      );
    }
  }
}

function duplicateError(file, store, remap, nx, ny, n, cell, lattices) {
  const [rx, ry, rz] = remap;
  let earlier = 0;
  while (rx[store.ix[earlier]] + nx * (ry[store.iy[earlier]] + ny * rz[store.iz[earlier]]) !== cell)
    earlier++;
  const lines = dataLineNumbers(file, [earlier, n]);
  const i = cell % nx;
  const j = Math.floor(cell / nx) % ny;
  const k = Math.floor(cell / (nx * ny));
  const at = lattices.map((lattice, a) => lattice.first + [i, j, k][a] * lattice.spacing);
  return new InputError(
    `${file}:${lines[1]}: duplicate point x = ${at[0]}, y = ${at[1]}, z = ${at[2]} ` +
      `(already on line ${lines[0]}); remove one of the two lines`,
  );
}

/** Line numbers of the given data-point ordinals (only used to word an error). */
function dataLineNumbers(file, ordinals) {
  const text = fs.readFileSync(file, 'latin1').split('\n');
  const result = [];
  let ordinal = 0;
  for (let line = 0; line < text.length && result.length < ordinals.length; line++) {
    const trimmed = text[line].trim();
    if (trimmed === '' || trimmed[0] === '#' || trimmed[0] === '!') continue;
    if (ordinals.includes(ordinal)) result.push(line + 1);
    ordinal++;
  }
  return result;
}

/** The distinct values seen along one axis, with the line each first appeared on. */
class AxisValues {
  constructor() {
    this.map = new Map();
    this.values = new Float64Array(256);
    this.firstLines = new Uint32Array(256);
    this.count = 0;
    // the value last asked for and its index (NaN: none yet)
    this.lastValue = NaN;
    this.lastIndex = 0;
  }

  /**
   * indexOf, trying the last value's index and the next first: coordinates cycle in file
   * order, so the next distinct value is the usual guess.
   */
  cachedIndexOf(value, line, file, name) {
    if (value === this.lastValue) return this.lastIndex;
    this.lastValue = value;
    const next = this.lastIndex + 1;
    if (next < this.count && this.values[next] === value) this.lastIndex = next;
    else if (this.values[0] === value && this.count > 0) this.lastIndex = 0;
    else this.lastIndex = this.indexOf(value, line, file, name);
    return this.lastIndex;
  }

  indexOf(value, line, file, name) {
    const known = this.map.get(value);
    if (known !== undefined) return known;
    if (value !== value || !Number.isFinite(value)) {
      throw new InputError(
        `${file}:${line}: coordinate ${name} is ${value}; coordinates must be finite numbers`,
      );
    }
    if (this.count === MAX_AXIS_VALUES) {
      throw new InputError(
        `${file}:${line}: more than ${MAX_AXIS_VALUES} distinct ${name} coordinates; is the grid regular?`,
      );
    }
    if (this.count === this.values.length) {
      this.values = grow(this.values, this.count * 2);
      this.firstLines = grow(this.firstLines, this.count * 2);
    }
    this.values[this.count] = value;
    this.firstLines[this.count] = line;
    this.map.set(value, this.count);
    return this.count++;
  }
}

/** Points as provisional axis indices and a value: 10 bytes a point. */
class PointStore {
  constructor(capacity) {
    this.capacity = Math.max(1024, capacity);
    this.count = 0;
    this.ix = new Uint16Array(this.capacity);
    this.iy = new Uint16Array(this.capacity);
    this.iz = new Uint16Array(this.capacity);
    this.value = new Float32Array(this.capacity);
  }

  reserve(capacity) {
    if (capacity <= this.capacity) return;
    this.capacity = capacity;
    this.ix = grow(this.ix, capacity);
    this.iy = grow(this.iy, capacity);
    this.iz = grow(this.iz, capacity);
    this.value = grow(this.value, capacity);
  }

  push(ix, iy, iz, value) {
    if (this.count === this.capacity) this.reserve(this.capacity * 2);
    const n = this.count++;
    this.ix[n] = ix;
    this.iy[n] = iy;
    this.iz[n] = iz;
    this.value[n] = value;
  }
}

/** Whether the bytes at `at` spell `word` (lower case), in any case. */
function matchesWord(buffer, at, word) {
  for (let n = 0; n < word.length; n++)
    if ((buffer[at + n] | 32) !== word.charCodeAt(n)) return false;
  return true;
}

function grow(array, capacity) {
  const bigger = new array.constructor(capacity);
  bigger.set(array);
  return bigger;
}
