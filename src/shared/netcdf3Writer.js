// A small classic NetCDF-3 writer: CDF-1, CDF-2 (64-bit offsets) or CDF-5 (64-bit sizes),
// fixed-size and record variables of any classic type, with attributes. Big-endian, as the
// format specifies (https://docs.unidata.ucar.edu/netcdf-c/current/file_format_specifications.html).
// Pure (typed arrays and DataView, no Buffer): the viewer's probe export writes its files with it
// in the page, and tools/fixtures/netcdf3Writer.js hands the same bytes to the tests and benches
// as Buffers. `netcdf3Layout` gives the header and where each variable's data goes, so large files
// can be written a record at a time.
const TYPES = {
  byte: 1,
  char: 2,
  short: 3,
  int: 4,
  float: 5,
  double: 6,
  ubyte: 7,
  ushort: 8,
  uint: 9,
  int64: 10,
  uint64: 11,
};
const SIZES = { 1: 1, 2: 1, 3: 2, 4: 4, 5: 4, 6: 8, 7: 1, 8: 2, 9: 4, 10: 8, 11: 8 };
// (false: big-endian)
const WRITERS = {
  1: (view, v, at) => view.setInt8(at, v),
  2: (view, v, at) => view.setUint8(at, typeof v === 'string' ? v.charCodeAt(0) : v),
  3: (view, v, at) => view.setInt16(at, v, false),
  4: (view, v, at) => view.setInt32(at, v, false),
  5: (view, v, at) => view.setFloat32(at, v, false),
  6: (view, v, at) => view.setFloat64(at, v, false),
  7: (view, v, at) => view.setUint8(at, v),
  8: (view, v, at) => view.setUint16(at, v, false),
  9: (view, v, at) => view.setUint32(at, v, false),
  10: (view, v, at) => view.setBigInt64(at, BigInt(v), false),
  11: (view, v, at) => view.setBigUint64(at, BigInt(v), false),
};
const utf8 = new TextEncoder();

const pad4 = (length) => (4 - (length % 4)) % 4;

/**
 * Values of a type name ('float', 'int', …) as big-endian bytes.
 * @param {string} typeName
 * @param {ArrayLike<number | bigint | string>} list
 * @returns {Uint8Array}
 */
export function encodeValues(typeName, list) {
  const type = TYPES[typeName];
  const size = SIZES[type];
  const bytes = new Uint8Array(size * list.length);
  const view = new DataView(bytes.buffer);
  for (let n = 0; n < list.length; n++) WRITERS[type](view, list[n], size * n);
  return bytes;
}

/**
 * @typedef {{ version?: 1 | 2 | 5, dimensions: Record<string, number>, record?: string,
 *   attributes?: object, variables: { name: string, dimensions: string[], type: string,
 *   attributes?: object, data?: ArrayLike<number> }[] }} Netcdf3Spec
 * `record` names the unlimited dimension (its entry in `dimensions` is the number of records);
 * attribute values: a string (char) or { type, values }
 */

/**
 * The header's bytes and each variable's place: `begin`, the `bytes` of one record (of the whole
 * variable when it has none), and `recordSize`, the stride from record to record.
 * @param {Netcdf3Spec} spec
 * @returns {{ header: Uint8Array, numrecs: number, recordSize: number, end: number,
 *   variables: { name: string, record: boolean, bytes: number, begin: number }[] }}
 */
export function netcdf3Layout(spec) {
  const version = spec.version ?? 1;
  const dimensionNames = Object.keys(spec.dimensions);
  const header = new HeaderBytes(version);
  header.parts.push(Uint8Array.of(0x43, 0x44, 0x46, version));
  const numrecs = spec.record ? spec.dimensions[spec.record] : 0;
  header.count(numrecs);
  header.int(dimensionNames.length === 0 ? 0 : 0x0a);
  header.count(dimensionNames.length);
  for (const dimension of dimensionNames) {
    header.name(dimension);
    header.count(dimension === spec.record ? 0 : spec.dimensions[dimension]);
  }
  header.attributes(spec.attributes);
  header.int(spec.variables.length === 0 ? 0 : 0x0b);
  header.count(spec.variables.length);
  const variables = spec.variables.map((variable) =>
    variableHeader(header, spec, dimensionNames, variable),
  );
  const { begin, records, recordSize } = placeData(variables, header.length());
  for (const variable of variables) {
    const slot = new DataView(variable.slot.buffer);
    if (version === 1) slot.setUint32(0, variable.begin, false);
    else slot.setBigUint64(0, BigInt(variable.begin), false);
  }
  return {
    header: concat(header.parts),
    numrecs,
    recordSize,
    end: records.length > 0 ? records[0].begin + numrecs * recordSize : begin,
    variables: variables.map(({ name, record, bytes, begin }) => ({ name, record, bytes, begin })),
  };
}

/**
 * One variable's entry in the header, its data's offset left as a `slot` to fill in once the
 * header's length is known; with whether it is a record variable and its `bytes` (per record).
 */
function variableHeader(header, spec, dimensionNames, variable) {
  header.name(variable.name);
  header.count(variable.dimensions.length);
  for (const dimension of variable.dimensions) header.count(dimensionNames.indexOf(dimension));
  header.attributes(variable.attributes);
  const type = TYPES[variable.type];
  header.int(type);
  const record = variable.dimensions[0] === spec.record && spec.record !== undefined;
  const values = variable.dimensions
    .slice(record ? 1 : 0)
    .reduce((n, d) => n * spec.dimensions[d], 1);
  const bytes = values * SIZES[type];
  header.count(Math.min(bytes + pad4(bytes), header.wide ? Number.MAX_SAFE_INTEGER : 2 ** 32 - 1));
  return { ...variable, record, bytes, slot: header.offset(0) };
}

/**
 * Sets each variable's `begin`: the fixed-size variables one after the other from `begin`, then
 * the records (a single record variable unpadded, as the format says).
 */
function placeData(variables, begin) {
  for (const variable of variables.filter((v) => !v.record)) {
    variable.begin = begin;
    begin += variable.bytes + pad4(variable.bytes);
  }
  const records = variables.filter((v) => v.record);
  for (const variable of records) {
    variable.begin = begin;
    begin += records.length === 1 ? variable.bytes : variable.bytes + pad4(variable.bytes);
  }
  const recordSize = records.length === 1 ? records[0].bytes : begin - (records[0]?.begin ?? 0);
  return { begin, records, recordSize };
}

/** Byte arrays one after the other. */
function concat(parts) {
  const whole = new Uint8Array(parts.reduce((sum, part) => sum + part.length, 0));
  let at = 0;
  for (const part of parts) {
    whole.set(part, at);
    at += part.length;
  }
  return whole;
}

/** A header as it is written: big-endian numbers, padded names and bytes, attribute lists. */
class HeaderBytes {
  constructor(version) {
    this.version = version;
    // CDF-5 counts in 64 bits
    this.wide = version === 5;
    this.parts = [];
  }

  length() {
    return this.parts.reduce((sum, part) => sum + part.length, 0);
  }

  int(value) {
    const bytes = new Uint8Array(4);
    new DataView(bytes.buffer).setUint32(0, value, false);
    this.parts.push(bytes);
  }

  count(value) {
    if (!this.wide) return this.int(value);
    const bytes = new Uint8Array(8);
    new DataView(bytes.buffer).setBigUint64(0, BigInt(value), false);
    this.parts.push(bytes);
  }

  /** An offset (32 bits in CDF-1, else 64), returned so that it can be written later. */
  offset(value) {
    const bytes = new Uint8Array(this.version === 1 ? 4 : 8);
    const view = new DataView(bytes.buffer);
    if (this.version === 1) view.setUint32(0, value, false);
    else view.setBigUint64(0, BigInt(value), false);
    this.parts.push(bytes);
    return bytes;
  }

  padded(bytes) {
    this.parts.push(bytes);
    if (pad4(bytes.length)) this.parts.push(new Uint8Array(pad4(bytes.length)));
  }

  name(text) {
    const bytes = utf8.encode(text);
    this.count(bytes.length);
    this.padded(bytes);
  }

  attributes(object = {}) {
    const entries = Object.entries(object);
    this.int(entries.length === 0 ? 0 : 0x0c);
    this.count(entries.length);
    for (const [key, value] of entries) {
      this.name(key);
      const text = typeof value === 'string';
      const bytes = text ? utf8.encode(value) : encodeValues(value.type, value.values);
      this.int(text ? TYPES.char : TYPES[value.type]);
      this.count(text ? bytes.length : value.values.length);
      this.padded(bytes);
    }
  }
}

/**
 * A whole file (every variable's `data` given) as one byte array.
 * @param {Netcdf3Spec} spec
 * @returns {Uint8Array}
 */
export function writeNetcdf3(spec) {
  const layout = netcdf3Layout(spec);
  const file = new Uint8Array(layout.end + pad4(layout.end));
  file.set(layout.header);
  layout.variables.forEach((placed, n) => {
    const variable = spec.variables[n];
    const data = encodeValues(variable.type, Array.from(variable.data));
    const records = placed.record ? layout.numrecs : 1;
    for (let r = 0; r < records; r++)
      file.set(
        data.subarray(r * placed.bytes, (r + 1) * placed.bytes),
        placed.begin + r * layout.recordSize,
      );
  });
  return file;
}
