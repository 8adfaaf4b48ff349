// Reads classic NetCDF-3 files (CDF-1, CDF-2 with 64-bit offsets, CDF-5 with 64-bit sizes) by
// their byte offsets: the header is parsed on opening, and each read takes only the bytes of the
// hyperslab asked for (one time step of a record variable is one run of bytes) into a typed array
// of the variable's type. Memory is that of the values read, never that of the file or of a whole
// variable. The format: https://docs.unidata.ucar.edu/netcdf-c/current/file_format_specifications.html
import { constants } from 'node:buffer';
import fs from 'node:fs';
import os from 'node:os';
import { InputError } from '../../support/InputError.js';
import { printable, printablePath } from '../../io/printable.js';

const TAG = { dimension: 10, variable: 11, attribute: 12 };
const STREAMING = 0xffffffff;
/** nc_type: the names netcdfjs gave (which callers compare against), sizes and typed arrays. */
const TYPES = {
  1: { name: 'byte', size: 1, Array: Int8Array },
  2: { name: 'char', size: 1, Array: Uint8Array },
  3: { name: 'short', size: 2, Array: Int16Array },
  4: { name: 'int', size: 4, Array: Int32Array },
  5: { name: 'float', size: 4, Array: Float32Array },
  6: { name: 'double', size: 8, Array: Float64Array },
  // CDF-5 only
  7: { name: 'ubyte', size: 1, Array: Uint8Array },
  8: { name: 'ushort', size: 2, Array: Uint16Array },
  9: { name: 'uint', size: 4, Array: Uint32Array },
  10: { name: 'int64', size: 8, Array: BigInt64Array },
  11: { name: 'uint64', size: 8, Array: BigUint64Array },
};
/** A hyperslab whose bytes lie within this span is read in one call, then picked apart. */
const ONE_READ_SPAN = 8 * 2 ** 20;
const LITTLE_ENDIAN = os.endianness() === 'LE';

/**
 * @param {string} file
 * @returns {import('./netcdfFile.js').NetcdfFile}
 */
export function openNetcdf3(file) {
  const fd = fs.openSync(file, 'r');
  try {
    const fileSize = fs.fstatSync(fd).size;
    const header = readHeader(fd, file, fileSize);
    const layout = dataLayout(header, file, fileSize);
    return classicFile(fd, file, header, layout);
  } catch (error) {
    fs.closeSync(fd);
    throw error;
  }
}

/** A cursor over the header's bytes that reads more of the file as the parse needs it. */
class HeaderReader {
  constructor(fd, file, fileSize) {
    Object.assign(this, { fd, file, fileSize, position: 0 });
    this.buffer = Buffer.alloc(0);
    this.#load(Math.min(fileSize, 64 * 1024));
  }

  #load(length) {
    const buffer = Buffer.alloc(length);
    const got = readFully(this.fd, buffer, 0, length, 0);
    this.buffer = buffer.subarray(0, got);
  }

  /** Makes sure `count` more bytes are there; past the end of the file is a truncated header. */
  need(count, what) {
    const end = this.position + count;
    if (end <= this.buffer.length) return;
    if (end > this.fileSize) {
      throw new InputError(
        `${printablePath(this.file)}: the NetCDF-3 header ends early (reading ${what} at byte ${this.position}, ` +
          `${count} bytes, past the end of the file at ${this.fileSize}); the file is truncated or ` +
          'not NetCDF: copy or write it again',
      );
    }
    this.#load(Math.min(this.fileSize, Math.max(end, 2 * this.buffer.length)));
  }

  remaining() {
    return this.fileSize - this.position;
  }

  uint32(what) {
    this.need(4, what);
    const value = this.buffer.readUInt32BE(this.position);
    this.position += 4;
    return value;
  }

  uint64(what) {
    this.need(8, what);
    const value = this.buffer.readBigUInt64BE(this.position);
    this.position += 8;
    if (value > BigInt(Number.MAX_SAFE_INTEGER)) corrupt(this, `${what} ${value} is absurd`);
    return Number(value);
  }

  bytes(count, what) {
    this.need(count, what);
    const bytes = this.buffer.subarray(this.position, this.position + count);
    this.position += count + ((4 - (count % 4)) % 4);
    return bytes;
  }
}

function corrupt(reader, why) {
  throw new InputError(
    `${printablePath(reader.file)}: not a valid NetCDF-3 file (${why}, byte ${reader.position} of the header); ` +
      'the file is corrupt or truncated: copy or write it again',
  );
}

function readHeader(fd, file, fileSize) {
  const reader = new HeaderReader(fd, file, fileSize);
  const magic = reader.bytes(4, 'the signature');
  const version = magic[3];
  if (magic.toString('latin1', 0, 3) !== 'CDF' || ![1, 2, 5].includes(version))
    corrupt(reader, 'no CDF-1, CDF-2 or CDF-5 signature');
  const wide = version === 5;
  // sizes and counts: 32-bit (64-bit in CDF-5); offsets: 32-bit in CDF-1 only
  const count = (what) => (wide ? reader.uint64(what) : reader.uint32(what));
  const offset = (what) => (version === 1 ? reader.uint32(what) : reader.uint64(what));
  const numrecsField = wide ? reader.uint64('numrecs') : reader.uint32('numrecs');
  const streaming = !wide && numrecsField === STREAMING;
  /** A list's tag and length (ABSENT is two zeros); each element takes at least `least` bytes. */
  const list = (tag, what, least) => {
    const found = reader.uint32(`the tag of the ${what}`);
    const length = count(`the number of ${what}`);
    if (found === 0 && length === 0) return 0;
    if (found !== tag) corrupt(reader, `tag ${found} where the ${what} should start`);
    if (length * least > reader.remaining()) corrupt(reader, `${length} ${what} declared`);
    return length;
  };
  const name = (what) => {
    const length = count(`the length of a ${what} name`);
    if (length > reader.remaining()) corrupt(reader, `a ${what} name of ${length} bytes`);
    return reader.bytes(length, `a ${what} name`).toString('utf8');
  };
  const attributes = (what) => {
    const out = {};
    const length = list(TAG.attribute, `attributes of ${what}`, 12);
    for (let n = 0; n < length; n++) {
      const key = name('attribute');
      const shown = printable(key);
      const code = reader.uint32(`the type of attribute ${shown}`);
      const type = typeOf(code, wide, () => corrupt(reader, `attribute ${shown} has type ${code}`));
      const values = count(`the length of attribute ${shown}`);
      if (values * type.size > reader.remaining())
        corrupt(reader, `attribute ${shown} of ${values} values`);
      out[key] = attributeValue(type, reader.bytes(values * type.size, `attribute ${shown}`));
    }
    return out;
  };

  const dimensions = [];
  const dimensionCount = list(TAG.dimension, 'dimensions', 8);
  for (let n = 0; n < dimensionCount; n++) {
    const dimensionName = name('dimension');
    dimensions.push({
      name: dimensionName,
      length: count(`the length of ${printable(dimensionName)}`),
    });
  }
  const globalAttributes = attributes('the file');
  const variables = [];
  const variableCount = list(TAG.variable, 'variables', 16);
  for (let n = 0; n < variableCount; n++) {
    const variableName = name('variable');
    const shown = printable(variableName);
    const rank = count(`the rank of ${shown}`);
    if (rank * 4 > reader.remaining()) corrupt(reader, `variable ${shown} of rank ${rank}`);
    const ids = Array.from({ length: rank }, () => count(`a dimension of ${shown}`));
    for (const id of ids) {
      if (id >= dimensions.length)
        corrupt(reader, `variable ${shown} on dimension ${id}, of ${dimensions.length}`);
    }
    const variableAttributes = attributes(variableName);
    const code = reader.uint32(`the type of ${shown}`);
    const type = typeOf(code, wide, () => corrupt(reader, `variable ${shown} of type ${code}`));
    count(`the size of ${shown}`); // vsize: recomputed from the shape (it saturates at 4 GiB)
    const begin = offset(`the offset of ${shown}`);
    variables.push({ name: variableName, ids, attributes: variableAttributes, type, begin });
  }
  return {
    version,
    numrecs: streaming ? null : numrecsField,
    dimensions,
    attributes: globalAttributes,
    variables,
    headerEnd: reader.position,
  };
}

function typeOf(code, wide, fail) {
  const type = TYPES[code];
  return type && (code <= 6 || wide) ? type : fail();
}

/** An attribute as callers expect it: text, one number, or an array of numbers. */
function attributeValue(type, bytes) {
  if (type.name === 'char') return bytes.toString('utf8').replace(/\0+$/, '');
  const values = Array.from(decode(type, Buffer.from(new Uint8Array(bytes).buffer)), Number);
  return values.length === 1 ? values[0] : values;
}

/** Big-endian bytes as a typed array of the type (swapped in place: the buffer is consumed). */
function decode(type, bytes) {
  // a typed array starts at a multiple of its element size
  const buffer =
    bytes.byteOffset % type.size === 0 ? bytes : Buffer.from(new Uint8Array(bytes).buffer);
  if (LITTLE_ENDIAN) {
    if (type.size === 2) buffer.swap16();
    else if (type.size === 4) buffer.swap32();
    else if (type.size === 8) buffer.swap64();
  }
  return new type.Array(buffer.buffer, buffer.byteOffset, buffer.length / type.size);
}

/**
 * Shapes, byte sizes and the record stride, checked against the file: sizes that overflow and
 * data past the end of the file are errors here, not at a read.
 */
function dataLayout(header, file, fileSize) {
  const fail = (why) => {
    throw new InputError(
      `${printablePath(file)}: not a valid NetCDF-3 file (${why}); the file is corrupt or truncated: copy or ` +
        'write it again',
    );
  };
  const recordId = header.dimensions.findIndex((dimension) => dimension.length === 0);
  const variables = header.variables.map((variable) => {
    const record = variable.ids.length > 0 && variable.ids[0] === recordId;
    const inner = variable.ids.slice(record ? 1 : 0).map((id) => header.dimensions[id].length);
    let values = 1;
    for (const length of inner) values *= length;
    const bytes = values * variable.type.size;
    if (!Number.isSafeInteger(bytes))
      fail(
        `variable ${printable(variable.name)} declares ${inner.join(' × ')} values, more than can exist`,
      );
    // a variable's space is padded to 4 bytes (a lone record variable's records are not)
    return { ...variable, record, bytes, padded: bytes + ((4 - (bytes % 4)) % 4) };
  });
  const records = variables.filter((variable) => variable.record);
  const recordSize =
    records.length === 1 ? records[0].bytes : records.reduce((sum, v) => sum + v.padded, 0);
  const recordBegin = Math.min(...records.map((variable) => variable.begin));
  let numrecs = header.numrecs;
  if (numrecs === null) {
    // a file still being written ("streaming"): as many records as it holds
    numrecs = recordSize > 0 ? Math.floor((fileSize - recordBegin) / recordSize) : 0;
  }
  for (const variable of variables) {
    const end = variable.record
      ? variable.begin + (numrecs - 1) * recordSize + variable.bytes
      : variable.begin + variable.bytes;
    if (variable.record && numrecs === 0) continue;
    if (!Number.isSafeInteger(end))
      fail(`variable ${printable(variable.name)} would end past 2^53 bytes`);
    if (variable.begin < header.headerEnd)
      fail(
        `variable ${printable(variable.name)} starts at byte ${variable.begin}, inside the header`,
      );
    if (end > fileSize) {
      throw new InputError(
        `${printablePath(file)}: variable ${printable(variable.name)} has its data up to byte ${end}` +
          (variable.record ? ` (${numrecs} records)` : '') +
          `, past the end of the file at ${fileSize}; the file is truncated (a copy cut short or ` +
          'a run that stopped while writing): copy or write it again',
      );
    }
  }
  return { recordId, recordSize, numrecs, variables };
}

function classicFile(fd, file, header, layout) {
  const dimensions = new Map(
    header.dimensions.map((dimension, id) => [
      dimension.name,
      id === layout.recordId ? layout.numrecs : dimension.length,
    ]),
  );
  const names = header.dimensions.map((dimension) => dimension.name);
  const variables = new Map();
  const placement = new Map();
  for (const variable of layout.variables) {
    const dimensionNames = variable.ids.map((id) => names[id]);
    variables.set(variable.name, {
      name: variable.name,
      dimensions: dimensionNames,
      shape: dimensionNames.map((dimension) => dimensions.get(dimension)),
      attributes: variable.attributes,
      type: variable.type.name,
    });
    placement.set(variable.name, variable);
  }
  let open = true;
  return {
    format: 'netcdf-3',
    file,
    version: header.version,
    dimensions,
    variables,
    attributes: header.attributes,
    /**
     * The values of a variable with the axes in `fixed` (axis → index) held at one index and
     * dropped, those in `ranges` (axis → [start, end)) cut to that range, the others whole, in C
     * order; text (char) as one string per row of its last axis.
     */
    read(name, fixed = {}, ranges = {}) {
      if (!open) throw new Error(`${printablePath(file)}: read after close`);
      const variable = variables.get(name);
      if (!variable)
        throw new InputError(`${printablePath(file)}: no variable "${printablePath(name)}"`);
      const where = placement.get(name);
      const buffer = readHyperslab(
        fd,
        file,
        where,
        variable.shape,
        fixed,
        ranges,
        layout.recordSize,
      );
      if (where.type.name === 'char') return textRows(buffer, variable.shape, fixed);
      const values = decode(where.type, buffer);
      return where.type.size === 8 && !(values instanceof Float64Array)
        ? Float64Array.from(values, Number)
        : values;
    },
    close() {
      if (open) fs.closeSync(fd);
      open = false;
    },
  };
}

/**
 * The bytes of a hyperslab, in C order: the trailing axes that are taken whole (and the first one
 * that is not) make runs of contiguous bytes; the axes before them are stepped through.
 */
function readHyperslab(fd, file, variable, shape, fixed, ranges, recordSize) {
  checkHyperslab(file, variable, shape, fixed, ranges);
  const slab = hyperslabRuns(variable, shape, fixed, ranges, recordSize);
  const { run } = slab;
  const total = slab.count * run;
  if (total > constants.MAX_LENGTH)
    throw new InputError(
      `${printablePath(file)}: ${printable(variable.name)}: ${total} bytes asked for at once, more than one buffer holds ` +
        `(${constants.MAX_LENGTH}); Canyon reads a time step at a time: split the variable into ` +
        'time steps (ncks -d) or smaller files',
    );
  const out = Buffer.allocUnsafeSlow(total);
  if (total === 0) return out;
  const positions = runPositions(variable, slab);
  const first = positions[0];
  const span = positions.at(-1) + run - first;
  const short = () => {
    throw new InputError(
      `${printablePath(file)}: ${printable(variable.name)}: the file ends before its data (it was cut short while being ` +
        'read?); copy or write it again',
    );
  };
  if (slab.count > 1 && span <= ONE_READ_SPAN) {
    const block = Buffer.allocUnsafe(span);
    if (readFully(fd, block, 0, span, first) < span) short();
    positions.forEach((position, n) =>
      block.copy(out, n * run, position - first, position - first + run),
    );
  } else {
    positions.forEach((position, n) => {
      if (readFully(fd, out, n * run, run, position) < run) short();
    });
  }
  return out;
}

/** Refuses indices (`fixed`) and ranges outside the variable's shape, or on an axis it lacks. */
function checkHyperslab(file, variable, shape, fixed, ranges) {
  const rank = shape.length;
  for (const [axis, index] of Object.entries(fixed)) {
    if (!(Number(axis) < rank) || !(index >= 0 && index < shape[axis]))
      throw new Error(
        `${printablePath(file)}: ${printable(variable.name)}: index ${index} on axis ${axis} is outside`,
      );
  }
  for (const [axis, [start, end]] of Object.entries(ranges)) {
    if (
      !(Number(axis) < rank) ||
      axis in fixed ||
      !(start >= 0 && start < end && end <= shape[axis])
    )
      throw new Error(
        `${printablePath(file)}: ${printable(variable.name)}: range ${start}…${end} on axis ${axis} is outside`,
      );
  }
}

/**
 * How a hyperslab is read: runs of `run` contiguous bytes, `count` of them, one for each index
 * of the `outer` axes before the run's (from `starts`, `counts` long, `strides` apart in bytes).
 */
function hyperslabRuns(variable, shape, fixed, ranges, recordSize) {
  const size = variable.type.size;
  const rank = shape.length;
  // byte strides: within a record (or the variable), and from record to record on axis 0
  const strides = new Array(rank);
  let step = size;
  for (let axis = rank - 1; axis >= 0; axis--) {
    strides[axis] = variable.record && axis === 0 ? recordSize : step;
    step *= shape[axis];
  }
  const starts = shape.map((_, axis) =>
    axis in fixed ? fixed[axis] : axis in ranges ? ranges[axis][0] : 0,
  );
  const counts = shape.map((length, axis) =>
    axis in fixed ? 1 : axis in ranges ? ranges[axis][1] - ranges[axis][0] : length,
  );
  // the run: trailing whole axes, then one more (a record variable's records are apart)
  let run = size;
  let outer = rank;
  while (outer > (variable.record ? 1 : 0)) {
    const axis = outer - 1;
    run *= counts[axis];
    outer = axis;
    if (counts[axis] !== shape[axis]) break;
  }
  let count = 1;
  for (let axis = 0; axis < outer; axis++) count *= counts[axis];
  return { strides, starts, counts, run, outer, count };
}

/** The file position of each run of a hyperslab (hyperslabRuns), in C order. */
function runPositions(variable, { strides, starts, counts, outer, count }) {
  const rank = starts.length;
  const positions = [];
  const index = starts.slice(0, outer);
  for (let n = 0; n < count; n++) {
    let position = variable.begin;
    for (let axis = 0; axis < rank; axis++)
      position += (axis < outer ? index[axis] : starts[axis]) * strides[axis];
    positions.push(position);
    for (let axis = outer - 1; axis >= 0; axis--) {
      if (++index[axis] < starts[axis] + counts[axis]) break;
      index[axis] = starts[axis];
    }
  }
  return positions;
}

/** Reads up to `length` bytes at `position` (several calls where the system returns fewer). */
function readFully(fd, buffer, offset, length, position) {
  let done = 0;
  while (done < length) {
    const chunk = Math.min(length - done, 2 ** 30);
    const got = fs.readSync(fd, buffer, offset + done, chunk, position + done);
    if (got === 0) break;
    done += got;
  }
  return done;
}

/** Characters as strings, one per row of the last (kept) axis, trailing NULs removed. */
function textRows(buffer, shape, fixed) {
  const last = shape.length - 1;
  const width = shape.length === 0 || last in fixed ? 1 : shape[last];
  const rows = [];
  for (let start = 0; start < buffer.length; start += width)
    rows.push(buffer.toString('utf8', start, start + width).replace(/\0+$/, ''));
  return rows;
}
