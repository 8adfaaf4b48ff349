// Decompresses Blosc (version 1) frames, the compressor zarr-python puts on Zarr v2 arrays by
// default, in plain JavaScript (a WebAssembly build would need the page to allow evaluated
// strings): its blocks, each in one stream or split into one per byte of the type, compressed
// with LZ4 (xarray's default), Zstandard (fzstd) or stored; then the byte shuffle undone.
// BloscLZ, Snappy, zlib and bit shuffle are named and refused.
import { decompress as zstd } from 'fzstd';

const MEMCPYED = 0x2;
const SHUFFLE = 0x1;
const BIT_SHUFFLE = 0x4;
const DONT_SPLIT = 0x10;
const MAX_SPLITS = 16;
const MIN_BUFFERSIZE = 128;
const CODECS = ['blosclz', 'lz4', 'snappy', 'zlib', 'zstd'];

/** The bytes of a Blosc frame. */
export function bloscDecompress(frame) {
  const view = new DataView(frame.buffer, frame.byteOffset, frame.byteLength);
  const flags = frame[2];
  const typesize = frame[3];
  const nbytes = view.getUint32(4, true);
  const blocksize = view.getUint32(8, true);
  const out = new Uint8Array(nbytes);
  if (flags & MEMCPYED) {
    out.set(frame.subarray(16, 16 + nbytes));
    return out;
  }
  const codec = CODECS[flags >> 5] ?? `compressor ${flags >> 5}`;
  if (codec !== 'lz4' && codec !== 'zstd')
    throw new Error(`Blosc with ${codec} is not read (Canyon reads Blosc with lz4 or zstd)`);
  if (flags & BIT_SHUFFLE) throw new Error('Blosc bit shuffle is not read (byte shuffle is)');
  const blocks = Math.ceil(nbytes / blocksize);
  for (let b = 0; b < blocks; b++) {
    const start = view.getInt32(16 + 4 * b, true);
    const size = Math.min(blocksize, nbytes - b * blocksize);
    const split =
      !(flags & DONT_SPLIT) &&
      typesize <= MAX_SPLITS &&
      size === blocksize &&
      blocksize / typesize >= MIN_BUFFERSIZE;
    const block = decodeBlock(frame, view, start, size, split ? typesize : 1, codec);
    out.set(flags & SHUFFLE && typesize > 1 ? unshuffle(block, typesize) : block, b * blocksize);
  }
  return out;
}

/** One block: its streams, each a 32-bit compressed size and the bytes (stored when equal). */
function decodeBlock(frame, view, start, size, streams, codec) {
  const block = new Uint8Array(size);
  const each = size / streams;
  let at = start;
  for (let s = 0; s < streams; s++) {
    const compressed = view.getInt32(at, true);
    const bytes = frame.subarray(at + 4, at + 4 + compressed);
    at += 4 + compressed;
    const part =
      compressed === each
        ? bytes
        : codec === 'lz4'
          ? lz4Block(bytes, each)
          : zstd(bytes, new Uint8Array(each));
    block.set(part.subarray(0, each), s * each);
  }
  return block;
}

/** An LZ4 block (no frame header) of a known decompressed size. */
export function lz4Block(input, size) {
  const out = new Uint8Array(size);
  let i = 0;
  let o = 0;
  while (i < input.length) {
    const token = input[i++];
    let literals = token >> 4;
    if (literals === 15) for (let b = 255; b === 255; literals += b) b = input[i++];
    out.set(input.subarray(i, i + literals), o);
    i += literals;
    o += literals;
    if (i >= input.length) break;
    const offset = input[i] | (input[i + 1] << 8);
    i += 2;
    let match = (token & 15) + 4;
    if ((token & 15) === 15) for (let b = 255; b === 255; match += b) b = input[i++];
    if (offset === 0 || offset > o) throw new Error('LZ4: a corrupt block (bad offset)');
    // byte by byte: a match may overlap what it copies
    for (let n = 0; n < match; n++, o++) out[o] = out[o - offset];
  }
  if (o !== size) throw new Error(`LZ4: the block gives ${o} bytes, not ${size}`);
  return out;
}

/** Bytes shuffled by Blosc (byte k of every element together) back in element order. */
function unshuffle(bytes, typesize) {
  const out = new Uint8Array(bytes.length);
  const count = Math.floor(bytes.length / typesize);
  for (let k = 0; k < typesize; k++)
    for (let n = 0; n < count; n++) out[n * typesize + k] = bytes[k * count + n];
  // a remainder the shuffle left alone
  out.set(bytes.subarray(count * typesize), count * typesize);
  return out;
}
