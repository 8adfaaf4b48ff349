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

/**
 * The bytes of a Blosc frame, which must decompress to `expected` bytes (the chunk's size) when
 * given: every size and offset of the frame is checked against it and the frame's own length
 * before anything is allocated or copied, so a damaged or hostile frame ends in an error, not in
 * gigabytes or a page frozen in a match loop.
 */
export function bloscDecompress(frame, expected) {
  if (frame.length < 16) throw new Error(`Blosc: a frame of ${frame.length} bytes has no header`);
  const view = new DataView(frame.buffer, frame.byteOffset, frame.byteLength);
  const flags = frame[2];
  const typesize = Math.max(1, frame[3]);
  const nbytes = view.getUint32(4, true);
  const blocksize = view.getUint32(8, true);
  if (expected !== undefined && nbytes !== expected)
    throw new Error(`Blosc: the frame declares ${nbytes} bytes where the chunk holds ${expected}`);
  if (flags & MEMCPYED) {
    if (frame.length < 16 + nbytes)
      throw new Error(`Blosc: a stored frame of ${nbytes} bytes is cut short`);
    return frame.slice(16, 16 + nbytes);
  }
  const codec = CODECS[flags >> 5] ?? `compressor ${flags >> 5}`;
  if (codec !== 'lz4' && codec !== 'zstd')
    throw new Error(`Blosc with ${codec} is not read (Canyon reads Blosc with lz4 or zstd)`);
  if (flags & BIT_SHUFFLE) throw new Error('Blosc bit shuffle is not read (byte shuffle is)');
  const out = new Uint8Array(nbytes);
  if (nbytes === 0) return out;
  if (blocksize === 0 || blocksize > nbytes + MIN_BUFFERSIZE)
    throw new Error(`Blosc: a block size of ${blocksize} for ${nbytes} bytes`);
  const blocks = Math.ceil(nbytes / blocksize);
  if (16 + 4 * blocks > frame.length)
    throw new Error(`Blosc: the frame is cut short in its table of ${blocks} blocks`);
  for (let b = 0; b < blocks; b++) {
    const start = view.getInt32(16 + 4 * b, true);
    if (start < 16 + 4 * blocks || start >= frame.length)
      throw new Error(`Blosc: block ${b} starts at ${start}, outside the frame`);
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
  const each = Math.floor(size / streams);
  let at = start;
  for (let s = 0; s < streams; s++) {
    if (at + 4 > frame.length) throw new Error('Blosc: a block is cut short');
    const compressed = view.getInt32(at, true);
    if (compressed < 0 || at + 4 + compressed > frame.length)
      throw new Error(`Blosc: a stream of ${compressed} bytes runs past the frame`);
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

/**
 * An LZ4 block (no frame header) of a known decompressed size: every literal run and match is
 * checked against the input's and the output's lengths before it is copied.
 */
export function lz4Block(input, size) {
  const out = new Uint8Array(size);
  let i = 0;
  let o = 0;
  const length = (start) => {
    let total = start;
    for (let b = 255; b === 255; total += b) {
      if (i >= input.length) throw new Error('LZ4: a corrupt block (a length runs past its end)');
      b = input[i++];
    }
    return total;
  };
  while (i < input.length) {
    const token = input[i++];
    const literals = token >> 4 === 15 ? length(15) : token >> 4;
    if (i + literals > input.length || o + literals > size)
      throw new Error('LZ4: a corrupt block (literals run past its end)');
    out.set(input.subarray(i, i + literals), o);
    i += literals;
    o += literals;
    if (i >= input.length) break;
    if (i + 2 > input.length) throw new Error('LZ4: a corrupt block (an offset is cut short)');
    const offset = input[i] | (input[i + 1] << 8);
    i += 2;
    const match = (token & 15) === 15 ? length(15) + 4 : (token & 15) + 4;
    if (offset === 0 || offset > o) throw new Error('LZ4: a corrupt block (bad offset)');
    if (o + match > size) throw new Error(`LZ4: the block gives more than ${size} bytes`);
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
