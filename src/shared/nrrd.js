// NRRD volumes (teem's "nearly raw raster data", http://teem.sourceforge.net/nrrd/format.html):
// an attached text header (NRRD000N, then `field: value` lines up to a blank line) and the data,
// raw, gzip (through the platform's DecompressionStream) or ascii, of the integer and float
// types in either byte order. What Canyon reads of it: a scalar volume of sizes [x, y, z] (x
// fastest; a 4D file's first axis of components gives its first component), and its spacings.
// codesOfNrrd() makes the codes the ray caster draws: 1..255 over the range of the values (the
// header's min and max where both are given, else the data's), 0 for what is no number (NaN, ±∞),
// which the renderer treats as missing, as code 0 of an atlas. A volume is bounded by its header
// (frameBounds.js) before its data is decoded, and gzip data is inflated to its declared size at
// most.
import { checkDecodedSize, MAX_NRRD_BYTES, MAX_NRRD_VOXELS } from './frameBounds.js';
import { inflateBounded } from './inflate.js';

const TYPES = {
  int8: ['Int8', 1],
  uint8: ['Uint8', 1],
  int16: ['Int16', 2],
  uint16: ['Uint16', 2],
  int32: ['Int32', 4],
  uint32: ['Uint32', 4],
  float: ['Float32', 4],
  double: ['Float64', 8],
};
// the format's other names of its types
const ALIASES = {
  'signed char': 'int8',
  char: 'int8',
  uchar: 'uint8',
  'unsigned char': 'uint8',
  short: 'int16',
  'short int': 'int16',
  'signed short': 'int16',
  'signed short int': 'int16',
  ushort: 'uint16',
  'unsigned short': 'uint16',
  'unsigned short int': 'uint16',
  int: 'int32',
  'signed int': 'int32',
  uint: 'uint32',
  'unsigned int': 'uint32',
  float32: 'float',
  float64: 'double',
};

/** Whether bytes begin as an NRRD file does. */
export function isNrrd(bytes) {
  const start = new Uint8Array(bytes, 0, Math.min(4, bytes.byteLength));
  return String.fromCharCode(...start) === 'NRRD';
}

/**
 * Reads an NRRD file. `name` names it in errors. Returns { sizes: [x, y, z], spacings (1 where
 * not given), type, components, values (one number a voxel, x fastest), min, max (the header's,
 * or undefined), content }.
 */
export async function readNrrd(buffer, file = 'the NRRD file') {
  const { fields, dataStart } = nrrdHeader(new Uint8Array(buffer), file);
  // a file made in memory says what it is (a PixelTexture3D's image)
  const name = fields.content ?? file;
  const type = ALIASES[fields.type] ?? fields.type;
  if (!TYPES[type])
    throw new Error(
      `${name} has type "${fields.type}"; Canyon reads ${Object.keys(TYPES).join(', ')}`,
    );
  if (fields['data file'] || fields.datafile)
    throw new Error(`${name} keeps its data in another file; attach it (unu save -f nrrd)`);
  const sizes = (fields.sizes ?? '').trim().split(/\s+/).map(Number);
  const dimension = Number(fields.dimension);
  if (sizes.length !== dimension || !sizes.every((n) => Number.isInteger(n) && n > 0))
    throw new Error(`${name}'s sizes "${fields.sizes}" are not ${dimension} whole numbers`);
  if (dimension !== 3 && dimension !== 4)
    throw new Error(`${name} has ${dimension} dimensions; a volume has 3 (or 4, components first)`);
  const components = dimension === 4 ? sizes[0] : 1;
  const volume = dimension === 4 ? sizes.slice(1) : sizes;
  const count = components * volume[0] * volume[1] * volume[2];
  // bounded before anything is decoded or allocated: a few bytes of header can claim gigabytes
  if (count / components > MAX_NRRD_VOXELS)
    throw new Error(
      `${name}'s sizes ${volume.join(' × ')} are more than the ${MAX_NRRD_VOXELS} voxels Canyon reads of an NRRD volume in a page; crop or subsample it`,
    );
  const bytes = count * TYPES[type][1];
  checkDecodedSize(name, count, TYPES[type][1], MAX_NRRD_BYTES, 'data');
  const data = await decoded(buffer.slice(dataStart), fields.encoding ?? 'raw', name, bytes);
  const values = numbers(data, type, fields.endian, count, components, name);
  const spacings = (fields.spacings ?? '').trim().split(/\s+/).map(Number);
  return {
    sizes: volume,
    spacings: volume.map((_, n) =>
      Number.isFinite(spacings[n + dimension - 3]) ? spacings[n + dimension - 3] : 1,
    ),
    type,
    components,
    values,
    min: fields.min === undefined ? undefined : Number(fields.min),
    max: fields.max === undefined ? undefined : Number(fields.max),
    content: fields.content,
  };
}

/** The header's fields (names lower case) and where the data begins. */
function nrrdHeader(bytes, name) {
  let end = -1;
  for (let n = 0; n < bytes.length - 1; n++) {
    if (bytes[n] === 10 && (bytes[n + 1] === 10 || (bytes[n + 1] === 13 && bytes[n + 2] === 10))) {
      end = n;
      break;
    }
  }
  if (end < 0) throw new Error(`${name} has no blank line ending its NRRD header`);
  const text = new TextDecoder().decode(bytes.subarray(0, end));
  const lines = text.split(/\r?\n/);
  if (!/^NRRD000[1-5]$/.test(lines[0].trim()))
    throw new Error(`${name} does not begin with an NRRD magic line (NRRD0001 … NRRD0005)`);
  const fields = {};
  for (const line of lines.slice(1)) {
    if (line.startsWith('#') || line.includes(':=')) continue;
    const colon = line.indexOf(': ');
    if (colon > 0) fields[line.slice(0, colon).trim().toLowerCase()] = line.slice(colon + 2).trim();
  }
  const dataStart = end + (bytes[end + 1] === 13 ? 3 : 2);
  return { fields, dataStart };
}

/** The data's bytes (or text, for ascii) after its encoding; gzip inflated to `bytes` at most. */
async function decoded(data, encoding, name, bytes) {
  if (encoding === 'raw') return data;
  if (encoding === 'gzip' || encoding === 'gz') {
    const inflated = await inflateBounded(new Uint8Array(data), 'gzip', bytes, name);
    return inflated.buffer.slice(0, inflated.length);
  }
  if (encoding === 'ascii' || encoding === 'text' || encoding === 'txt')
    return new TextDecoder().decode(data);
  throw new Error(`${name}'s encoding "${encoding}" is not read (raw, gzip and ascii are)`);
}

/** The first component of each voxel as numbers. */
function numbers(data, type, endian = 'little', count, components, name) {
  const values = new Float64Array(count / components);
  if (typeof data === 'string') {
    const tokens = data.trim().split(/[\s,]+/);
    if (tokens.length < count)
      throw new Error(`${name} has ${tokens.length} values; its sizes need ${count}`);
    for (let n = 0; n < values.length; n++) values[n] = Number(tokens[n * components]);
    return values;
  }
  const [getter, size] = TYPES[type];
  if (data.byteLength < count * size)
    throw new Error(
      `${name} has ${data.byteLength} bytes of data; its sizes and type need ${count * size}`,
    );
  const view = new DataView(data);
  const little = endian !== 'big';
  const read = view[`get${getter}`].bind(view);
  for (let n = 0; n < values.length; n++) values[n] = read(n * components * size, little);
  return values;
}

/**
 * The codes of an NRRD volume (readNrrd): 1..255 spread over [min, max] (the header's where both
 * are given, else the finite values' range; a single value becomes 255), 0 where a value is no
 * number. Returns a Uint8Array, x fastest.
 */
export function codesOfNrrd({ values, min, max }) {
  let low = min;
  let high = max;
  if (!(Number.isFinite(low) && Number.isFinite(high) && high >= low)) {
    low = Infinity;
    high = -Infinity;
    for (const value of values) {
      if (!Number.isFinite(value)) continue;
      if (value < low) low = value;
      if (value > high) high = value;
    }
  }
  const codes = new Uint8Array(values.length);
  const scale = high > low ? 254 / (high - low) : 0;
  for (let n = 0; n < values.length; n++) {
    const value = values[n];
    if (!Number.isFinite(value)) continue;
    codes[n] = scale ? 1 + Math.round(Math.min(254, Math.max(0, (value - low) * scale))) : 255;
  }
  return codes;
}

/** An NRRD file (float, raw) of a volume's values: sizes [x, y, z], NaN where missing. */
export function writeNrrd(values, sizes, { min, max, content } = {}) {
  const header = [
    'NRRD0004',
    'type: float',
    'dimension: 3',
    `sizes: ${sizes.join(' ')}`,
    'endian: little',
    'encoding: raw',
    ...(content ? [`content: ${content}`] : []),
    ...(min === undefined ? [] : [`min: ${min}`, `max: ${max}`]),
  ];
  const text = new TextEncoder().encode(`${header.join('\n')}\n\n`);
  const floats = Float32Array.from(values);
  const file = new Uint8Array(text.length + floats.byteLength);
  file.set(text);
  file.set(new Uint8Array(floats.buffer), text.length);
  return file;
}
