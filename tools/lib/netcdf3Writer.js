// A small classic NetCDF-3 writer, for test fixtures and the benchmark's large files: CDF-1,
// CDF-2 (64-bit offsets) or CDF-5 (64-bit sizes), fixed-size and record variables of any classic
// type, with attributes. Big-endian, as the format specifies. `netcdf3Layout` gives the header
// and where each variable's data goes, so large files can be written a record at a time.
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
const WRITERS = {
  1: (b, v, n) => b.writeInt8(v, n),
  2: (b, v, n) => b.writeUInt8(typeof v === 'string' ? v.charCodeAt(0) : v, n),
  3: (b, v, n) => b.writeInt16BE(v, 2 * n),
  4: (b, v, n) => b.writeInt32BE(v, 4 * n),
  5: (b, v, n) => b.writeFloatBE(v, 4 * n),
  6: (b, v, n) => b.writeDoubleBE(v, 8 * n),
  7: (b, v, n) => b.writeUInt8(v, n),
  8: (b, v, n) => b.writeUInt16BE(v, 2 * n),
  9: (b, v, n) => b.writeUInt32BE(v, 4 * n),
  10: (b, v, n) => b.writeBigInt64BE(BigInt(v), 8 * n),
  11: (b, v, n) => b.writeBigUInt64BE(BigInt(v), 8 * n),
};

const pad4 = (length) => (4 - (length % 4)) % 4;

/** Values of a type name as big-endian bytes. */
export function encodeValues(typeName, list) {
  const type = TYPES[typeName];
  const buffer = Buffer.alloc(SIZES[type] * list.length);
  for (let n = 0; n < list.length; n++) WRITERS[type](buffer, list[n], n);
  return buffer;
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
 */
export function netcdf3Layout(spec) {
  const version = spec.version ?? 1;
  const dimensionNames = Object.keys(spec.dimensions);
  const header = new HeaderBytes(version);
  header.parts.push(Buffer.from([0x43, 0x44, 0x46, version]));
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
    if (version === 1) variable.slot.writeUInt32BE(variable.begin);
    else variable.slot.writeBigUInt64BE(BigInt(variable.begin));
  }
  return {
    header: Buffer.concat(header.parts),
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
    const b = Buffer.alloc(4);
    b.writeUInt32BE(value);
    this.parts.push(b);
  }

  count(value) {
    if (!this.wide) return this.int(value);
    const b = Buffer.alloc(8);
    b.writeBigUInt64BE(BigInt(value));
    this.parts.push(b);
  }

  /** An offset (32 bits in CDF-1, else 64), returned so that it can be written later. */
  offset(value) {
    const b = Buffer.alloc(this.version === 1 ? 4 : 8);
    if (this.version === 1) b.writeUInt32BE(value);
    else b.writeBigUInt64BE(BigInt(value));
    this.parts.push(b);
    return b;
  }

  padded(bytes) {
    this.parts.push(bytes);
    if (pad4(bytes.length)) this.parts.push(Buffer.alloc(pad4(bytes.length)));
  }

  name(text) {
    this.count(Buffer.byteLength(text));
    this.padded(Buffer.from(text));
  }

  attributes(object = {}) {
    const entries = Object.entries(object);
    this.int(entries.length === 0 ? 0 : 0x0c);
    this.count(entries.length);
    for (const [key, value] of entries) {
      this.name(key);
      const text = typeof value === 'string';
      this.int(text ? TYPES.char : TYPES[value.type]);
      this.count(text ? Buffer.byteLength(value) : value.values.length);
      this.padded(text ? Buffer.from(value) : encodeValues(value.type, value.values));
    }
  }
}

/** A whole file (every variable's `data` given) as one buffer. @param {Netcdf3Spec} spec */
export function writeNetcdf3(spec) {
  const layout = netcdf3Layout(spec);
  const file = Buffer.alloc(layout.end + pad4(layout.end));
  layout.header.copy(file);
  layout.variables.forEach((placed, n) => {
    const variable = spec.variables[n];
    const data = encodeValues(variable.type, Array.from(variable.data));
    const records = placed.record ? layout.numrecs : 1;
    for (let r = 0; r < records; r++)
      data.copy(
        file,
        placed.begin + r * layout.recordSize,
        r * placed.bytes,
        (r + 1) * placed.bytes,
      );
  });
  return file;
}
