// A minimal classic NetCDF-3 (CDF-1) writer for test fixtures: fixed-size variables of type
// short, int, float or double, with attributes. Big-endian, as the format specifies.
const TYPES = { byte: 1, char: 2, short: 3, int: 4, float: 5, double: 6 };
const SIZES = { 1: 1, 2: 1, 3: 2, 4: 4, 5: 4, 6: 8 };

/**
 * @param {{ dimensions: Record<string, number>, attributes?: object,
 *   variables: { name: string, dimensions: string[], type: string, attributes?: object, data: ArrayLike<number> }[] }} spec
 * attribute values: a string (char) or { type, values }
 */
export function writeNetcdf3(spec) {
  const dimensionNames = Object.keys(spec.dimensions);
  const parts = [];
  const int = (value) => {
    const b = Buffer.alloc(4);
    b.writeInt32BE(value);
    parts.push(b);
  };
  const padded = (bytes) => {
    parts.push(bytes);
    const pad = (4 - (bytes.length % 4)) % 4;
    if (pad) parts.push(Buffer.alloc(pad));
  };
  const name = (text) => {
    int(Buffer.byteLength(text));
    padded(Buffer.from(text));
  };
  const values = (type, list) => {
    const size = SIZES[type];
    const b = Buffer.alloc(size * list.length);
    list.forEach((value, n) => {
      if (type === 1) b.writeInt8(value, n);
      else if (type === 3) b.writeInt16BE(value, 2 * n);
      else if (type === 4) b.writeInt32BE(value, 4 * n);
      else if (type === 5) b.writeFloatBE(value, 4 * n);
      else b.writeDoubleBE(value, 8 * n);
    });
    return b;
  };
  const attributes = (object = {}) => {
    const entries = Object.entries(object);
    if (entries.length === 0) {
      int(0);
      int(0);
      return;
    }
    int(0x0c);
    int(entries.length);
    for (const [key, value] of entries) {
      name(key);
      if (typeof value === 'string') {
        int(TYPES.char);
        int(Buffer.byteLength(value));
        padded(Buffer.from(value));
      } else {
        const type = TYPES[value.type];
        int(type);
        int(value.values.length);
        padded(values(type, value.values));
      }
    }
  };
  parts.push(Buffer.from([0x43, 0x44, 0x46, 0x01]));
  int(0);
  int(0x0a);
  int(dimensionNames.length);
  for (const dimension of dimensionNames) {
    name(dimension);
    int(spec.dimensions[dimension]);
  }
  attributes(spec.attributes);
  // variable headers need data offsets: lay out the header first with placeholder offsets
  int(0x0b);
  int(spec.variables.length);
  const offsetSlots = [];
  for (const variable of spec.variables) {
    name(variable.name);
    int(variable.dimensions.length);
    for (const dimension of variable.dimensions) int(dimensionNames.indexOf(dimension));
    attributes(variable.attributes);
    const type = TYPES[variable.type];
    int(type);
    const bytes = variable.dimensions.reduce((n, d) => n * spec.dimensions[d], 1) * SIZES[type];
    int(bytes + ((4 - (bytes % 4)) % 4));
    offsetSlots.push(parts.length);
    int(0);
  }
  let offset = parts.reduce((sum, part) => sum + part.length, 0);
  for (const [n, variable] of spec.variables.entries()) {
    parts[offsetSlots[n]].writeInt32BE(offset);
    const type = TYPES[variable.type];
    const data = values(type, Array.from(variable.data));
    const pad = (4 - (data.length % 4)) % 4;
    offset += data.length + pad;
  }
  for (const variable of spec.variables)
    padded(values(TYPES[variable.type], Array.from(variable.data)));
  return Buffer.concat(parts);
}
