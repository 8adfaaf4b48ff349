// gzip and zlib decompression bounded by the size the data declares it holds: the platform's
// DecompressionStream read piece by piece into a buffer of that size, and stopped the moment the
// stream gives more. A megabyte of gzip can inflate to gigabytes; a frame source knows how many
// bytes its chunk or volume holds, and never reads past them.
import { formatBytes } from './frameBounds.js';

// compressed bytes given to the stream at a time (deflate inflates at most about 1000-fold)
const PIECE = 4096;

/**
 * The bytes `compressed` inflates to (`format`: 'gzip' or 'deflate', zlib's), at most `limit`;
 * more is an error naming `where`.
 * @returns {Promise<Uint8Array>}
 */
export async function inflateBounded(compressed, format, limit, where) {
  if (typeof DecompressionStream === 'undefined')
    throw new Error(
      `${where} is ${format}-compressed, and this browser has no DecompressionStream`,
    );
  const stream = new DecompressionStream(format);
  const writer = stream.writable.getWriter();
  const reader = stream.readable.getReader();
  // fed a piece at a time: a stream inflates each piece it is given whole, and one megabyte of
  // gzip given at once is a gigabyte in memory before the first read
  const feeding = (async () => {
    for (let at = 0; at < compressed.length; at += PIECE) {
      await writer.ready;
      await writer.write(compressed.subarray(at, at + PIECE));
    }
    await writer.close();
  })();
  feeding.catch(() => {});
  const out = new Uint8Array(limit);
  let length = 0;
  for (;;) {
    let piece;
    try {
      piece = await reader.read();
    } catch (error) {
      throw new Error(`${where}: its ${format} data is damaged (${error.message})`, {
        cause: error,
      });
    }
    if (piece.done) return out.subarray(0, length);
    if (length + piece.value.length > limit) {
      reader.cancel().catch(() => {});
      writer.abort().catch(() => {});
      throw new Error(
        `${where}: its ${format} data inflates past ${formatBytes(limit)}, the size it declares; ` +
          'it is damaged or hostile, and was not read',
      );
    }
    out.set(piece.value, length);
    length += piece.value.length;
  }
}
