// Reads an EULAG-style text dump: one point per line, `x y z value`, separated by spaces, tabs or
// commas, numbers with Fortran exponents (E or D), in any line order, coordinates either cell
// centres in metres or grid indices. The file is streamed in fixed-size chunks and parsed as
// bytes; memory holds the points (10 bytes each) and the grid, never the text.
import fs from 'node:fs';
import { InputError } from '../../lib/InputError.js';
import { latticeIndex, regularAxis } from '../../lib/regularAxis.js';
import { looksBinary, printable } from '../../lib/printable.js';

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
  let fd;
  try {
    fd = fs.openSync(file, 'r');
  } catch (error) {
    throw new InputError(`${file}: cannot open (${error.code}); check the path of --var`);
  }
  try {
    const bytes = fs.fstatSync(fd).size;
    if (bytes === 0)
      throw new InputError(`${file}: the file is empty; expected lines "x y z value"`);
    const axes = [new AxisValues(), new AxisValues(), new AxisValues()];
    const { store, buffer } = workspace;
    store.count = 0;
    let estimated = false;
    let carried = 0;
    let line = 1;
    let offset = 0;
    const numbers = new Float64Array(4);
    let cacheX = NaN,
      cacheIndexX = 0,
      cacheY = NaN,
      cacheIndexY = 0,
      cacheZ = NaN,
      cacheIndexZ = 0;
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
      let p = first && UTF8_BOM.every((byte, n) => buffer[n] === byte) ? 3 : 0;
      // parse complete lines; at the end of the file, the last line may have no newline
      for (;;) {
        let lineEnd = buffer.indexOf(LF, p);
        if (lineEnd < 0 || lineEnd >= end) {
          if (!last) break;
          lineEnd = end;
          if (p >= end) break;
        }
        let count = 0;
        let q = p;
        for (;;) {
          let c = buffer[q];
          while (q < lineEnd && (c === SPACE || c === TAB || c === COMMA || c === CR))
            c = buffer[++q];
          if (q >= lineEnd) break;
          if (count === 0 && (c === HASH || c === BANG)) {
            q = lineEnd;
            break;
          }
          if (count === 4) {
            count = -1;
            break;
          }
          // one number: [+-] digits [. digits] [(e|E|d|D) [+-] digits], or NaN
          let sign = 1;
          if (c === MINUS) {
            sign = -1;
            c = buffer[++q];
          } else if (c === PLUS) c = buffer[++q];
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
          let value;
          if (digits === 0) {
            if ((c | 32) === 110 && (buffer[q + 1] | 32) === 97 && (buffer[q + 2] | 32) === 110) {
              value = NaN;
              q += 3;
              c = buffer[q];
            } else if (matchesWord(buffer, q, 'inf')) {
              // Fortran writes Inf or Infinity; the value becomes missing later (counted)
              q += matchesWord(buffer, q, 'infinity') ? 8 : 3;
              value = sign * Infinity;
              c = buffer[q];
            } else {
              count = -1;
              break;
            }
          } else {
            const e = c | 32;
            if (e === 101 || e === 100) {
              c = buffer[++q];
              let exponentSign = 1;
              if (c === MINUS) {
                exponentSign = -1;
                c = buffer[++q];
              } else if (c === PLUS) c = buffer[++q];
              let written = 0;
              let exponentDigits = 0;
              while (c >= ZERO && c <= NINE) {
                written = written * 10 + (c - ZERO);
                exponentDigits++;
                c = buffer[++q];
              }
              if (exponentDigits === 0) {
                count = -1;
                break;
              }
              exponent += exponentSign * written;
            }
            value =
              exponent === 0
                ? mantissa
                : exponent > 0
                  ? mantissa * (exponent < 309 ? POWERS_OF_TEN[exponent] : Infinity)
                  : exponent > -309
                    ? mantissa / POWERS_OF_TEN[-exponent]
                    : mantissa / 1e300 / 10 ** (-exponent - 300);
            value *= sign;
          }
          if (q < lineEnd && !(c === SPACE || c === TAB || c === COMMA || c === CR)) {
            count = -1;
            break;
          }
          numbers[count++] = value;
        }
        if (count === 4) {
          const x = numbers[0],
            y = numbers[1],
            z = numbers[2];
          let value = numbers[3];
          if (value <= MISSING_THRESHOLD || value === missingValue) value = NaN;
          if (x !== cacheX) {
            cacheX = x;
            // coordinates cycle in file order: the next distinct value is the usual guess
            const axis = axes[0];
            const next = cacheIndexX + 1;
            if (next < axis.count && axis.values[next] === x) cacheIndexX = next;
            else if (axis.values[0] === x && axis.count > 0) cacheIndexX = 0;
            else cacheIndexX = axis.indexOf(x, line, file, 'x');
          }
          if (y !== cacheY) {
            cacheY = y;
            // coordinates cycle in file order: the next distinct value is the usual guess
            const axis = axes[1];
            const next = cacheIndexY + 1;
            if (next < axis.count && axis.values[next] === y) cacheIndexY = next;
            else if (axis.values[0] === y && axis.count > 0) cacheIndexY = 0;
            else cacheIndexY = axis.indexOf(y, line, file, 'y');
          }
          if (z !== cacheZ) {
            cacheZ = z;
            // coordinates cycle in file order: the next distinct value is the usual guess
            const axis = axes[2];
            const next = cacheIndexZ + 1;
            if (next < axis.count && axis.values[next] === z) cacheIndexZ = next;
            else if (axis.values[0] === z && axis.count > 0) cacheIndexZ = 0;
            else cacheIndexZ = axis.indexOf(z, line, file, 'z');
          }
          store.push(cacheIndexX, cacheIndexY, cacheIndexZ, value);
        } else if (count !== 0) {
          throw malformedLine(file, line, buffer.subarray(p, Math.min(lineEnd, p + 81)));
        }
        line++;
        p = lineEnd + 1;
        if (lineEnd >= end) break;
      }
      if (last) break;
      if (!estimated && line > 1) {
        // reserve for the whole file from the line length seen so far, to avoid regrowing
        store.reserve(Math.ceil((bytes / p) * (line - 1) * 1.02) + 1024);
        estimated = true;
      }
      carried = end - p;
      if (carried >= CHUNK_BYTES) {
        if (looksBinary(buffer.subarray(p, p + 4096))) throw binaryFile(file);
        throw new InputError(
          `${file}:${line}: line longer than ${CHUNK_BYTES} bytes; is this a text dump?`,
        );
      }
      buffer.copyWithin(0, p, end);
    }
    if (store.count === 0) {
      throw new InputError(`${file}: no data lines; expected lines "x y z value"`);
    }
    return { axes, store, bytes };
  } finally {
    fs.closeSync(fd);
  }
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
