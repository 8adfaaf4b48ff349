// Writes a PNG a band of rows at a time, as the rows are made: each band is filtered (Sub, as
// writePng filters) and fed to one deflate stream whose output goes to the file as IDAT chunks,
// so no whole image is ever held. Same signature, header and tEXt chunks as writePng, through
// the same temporary name and rename.
import fs from 'node:fs';
import zlib from 'node:zlib';
import { textChunk } from './pngFile.js';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
const COLOR_TYPES = { 1: 0, 3: 2, 4: 6 };
const SUB_FILTER = 1;

/** A chunk: length, type, data, CRC of type and data. */
function chunk(type, data) {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, 'latin1');
  const tail = Buffer.alloc(4);
  tail.writeUInt32BE(zlib.crc32(data, zlib.crc32(head.subarray(4, 8))), 0);
  return [head, data, tail];
}

function writeAll(fd, buffers) {
  let bytes = 0;
  for (const buffer of buffers) {
    for (let done = 0; done < buffer.length;)
      done += fs.writeSync(fd, buffer, done, buffer.length - done);
    bytes += buffer.length;
  }
  return bytes;
}

/**
 * Writes an 8-bit PNG of `channels` (1 grey, 3 RGB, 4 RGBA) from `bands`, an iterable of
 * Uint8Arrays each holding whole rows of interleaved pixels, top to bottom, `height` rows in
 * all; a band's array may be reused for the next once the iterator is asked for it. Returns
 * the file's size in bytes.
 */
export async function writePngStream(file, { width, height, channels, text = {} }, bands) {
  const rowBytes = width * channels;
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, COLOR_TYPES[channels], 0, 0, 0], 8);
  const partial = `${file}.partial`;
  const fd = fs.openSync(partial, 'w');
  let bytes = 0;
  try {
    bytes += writeAll(fd, [SIGNATURE, ...chunk('IHDR', header)]);
    for (const [keyword, value] of Object.entries(text))
      bytes += writeAll(fd, [textChunk(keyword, value)]);
    const deflate = zlib.createDeflate({ level: 6, chunkSize: 256 * 1024 });
    deflate.on('data', (data) => {
      bytes += writeAll(fd, chunk('IDAT', data));
    });
    const ended = new Promise((resolve, reject) => {
      deflate.on('end', resolve);
      deflate.on('error', reject);
    });
    let filtered = null;
    let rows = 0;
    for (const band of bands) {
      const count = band.length / rowBytes;
      if (!Number.isInteger(count) || rows + count > height)
        throw new Error(
          `a band of ${band.length} bytes is not whole rows of ${rowBytes} within ${height}`,
        );
      const length = count * (rowBytes + 1);
      if (filtered?.length !== length) filtered = Buffer.alloc(length);
      subFilter(band, count, rowBytes, channels, filtered);
      // (the callback comes once the stream has taken the whole band: `filtered` is free again)
      await new Promise((resolve, reject) =>
        deflate.write(filtered, (error) => (error ? reject(error) : resolve())),
      );
      rows += count;
    }
    if (rows !== height) throw new Error(`${rows} rows written of ${height}`);
    deflate.end();
    await ended;
    bytes += writeAll(fd, chunk('IEND', Buffer.alloc(0)));
  } finally {
    fs.closeSync(fd);
  }
  fs.renameSync(partial, file);
  return bytes;
}

/** Each row as PNG's Sub filter gives it: its filter byte, then each byte less the one a pixel before. */
function subFilter(pixels, rows, rowBytes, channels, out) {
  let target = 0;
  for (let row = 0; row < rows; row++) {
    const start = row * rowBytes;
    out[target++] = SUB_FILTER;
    for (let x = 0; x < channels; x++) out[target++] = pixels[start + x];
    for (let x = channels; x < rowBytes; x++)
      out[target++] = pixels[start + x] - pixels[start + x - channels];
  }
}
