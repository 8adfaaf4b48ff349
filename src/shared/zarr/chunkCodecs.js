// The bytes-to-bytes codecs of a Zarr chunk undone, bounded by the chunk's own size: gzip and zlib
// (the platform's DecompressionStream, inflateBounded), zstd (fzstd into a buffer of the chunk's
// size, its frame's declared content size checked first) and blosc (blosc.js, which checks every
// length against it). Pure and message-free, so the page runs it in a worker (chunkDecoder.js)
// and Node in place.
import { decompress as zstd } from 'fzstd';
import { bloscDecompress } from './blosc.js';
import { inflateBounded } from '../inflate.js';

export const COMPRESSORS = ['gzip', 'zlib', 'zstd', 'blosc'];

/**
 * The chunk's bytes after `compressors` (in the order to undo them), each stage at most
 * `expected` bytes (the chunk's decoded size); an error naming `where` otherwise.
 * @param {Uint8Array} bytes
 * @param {{ name: string }[]} compressors
 */
export async function decodeChunk(bytes, compressors, expected, where) {
  for (const codec of compressors) bytes = await undo(bytes, codec.name, expected, where);
  return bytes;
}

async function undo(bytes, name, expected, where) {
  if (name === 'gzip') return inflateBounded(bytes, 'gzip', expected, where);
  if (name === 'zlib') return inflateBounded(bytes, 'deflate', expected, where);
  if (name === 'zstd') return zstdBounded(bytes, expected, where);
  if (name === 'blosc') {
    try {
      return bloscDecompress(bytes, expected);
    } catch (error) {
      throw new Error(`${where}: ${error.message}`, { cause: error });
    }
  }
  throw new Error(`${where}: codec "${name}" is not read`);
}

/** A zstd frame decoded into exactly `expected` bytes: one that declares more is refused unread. */
function zstdBounded(bytes, expected, where) {
  const declared = zstdContentSize(bytes);
  if (declared !== null && declared !== expected)
    throw new Error(
      `${where}: its zstd frame declares ${declared} bytes where the chunk holds ${expected}; ` +
        'it is damaged or hostile, and was not read',
    );
  try {
    return zstd(bytes, new Uint8Array(expected));
  } catch (error) {
    throw new Error(`${where}: its zstd data is damaged (${error.message})`, { cause: error });
  }
}

/** The content size a zstd frame's header declares, or null where it declares none. */
export function zstdContentSize(bytes) {
  if (bytes.length < 6 || bytes[0] !== 0x28 || bytes[1] !== 0xb5 || bytes[2] !== 0x2f) return null;
  const descriptor = bytes[4];
  const singleSegment = (descriptor >> 5) & 1;
  const sizeFlag = descriptor >> 6;
  const dictionaryBytes = [0, 1, 2, 4][descriptor & 3];
  const sizeBytes = sizeFlag ? 1 << sizeFlag : singleSegment;
  if (!sizeBytes) return null;
  let at = 5 + (singleSegment ? 0 : 1) + dictionaryBytes;
  if (bytes.length < at + sizeBytes) return null;
  let size = 0;
  for (let n = sizeBytes - 1; n >= 0; n--) size = size * 256 + bytes[at + n];
  return sizeBytes === 2 ? size + 256 : size;
}
