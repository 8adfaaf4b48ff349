// PNG reading and writing for atlases and slice stacks (pngjs underneath). Writes go through a
// temporary name and a rename, so a PNG on disk is always whole.
import fs from 'node:fs';
import zlib from 'node:zlib';
import { PNG } from 'pngjs';
import { InputError } from '../support/InputError.js';

const COLOR_TYPES = { 1: 0, 3: 2, 4: 6 };

/** A tEXt chunk: keyword, NUL, text (latin-1), with its CRC. */
export function textChunk(keyword, text) {
  const body = Buffer.concat([
    Buffer.from(keyword, 'latin1'),
    Buffer.from([0]),
    Buffer.from(text, 'latin1'),
  ]);
  const chunk = Buffer.alloc(12 + body.length);
  chunk.writeUInt32BE(body.length, 0);
  chunk.write('tEXt', 4, 'latin1');
  body.copy(chunk, 8);
  chunk.writeUInt32BE(zlib.crc32(chunk.subarray(4, 8 + body.length)), 8 + body.length);
  return chunk;
}

/**
 * Writes 8-bit pixels with 1 (grey), 3 (RGB) or 4 (RGBA) interleaved channels, with optional
 * tEXt chunks (keyword → text) after the header.
 */
export function writePng(file, pixels, width, height, channels, text = {}) {
  const colorType = COLOR_TYPES[channels];
  const png = new PNG({
    width,
    height,
    colorType,
    inputColorType: colorType,
    inputHasAlpha: channels === 4,
  });
  png.data = Buffer.from(pixels.buffer, pixels.byteOffset, pixels.byteLength);
  // Sub filtering suits smooth fields and is quick; the adaptive default is slow on big atlases
  let bytes = PNG.sync.write(png, {
    colorType,
    inputColorType: colorType,
    inputHasAlpha: channels === 4,
    filterType: 1,
    deflateLevel: 6,
  });
  const chunks = Object.entries(text).map(([keyword, value]) => textChunk(keyword, value));
  // signature (8 bytes) and IHDR (25 bytes) first, then the text
  if (chunks.length > 0)
    bytes = Buffer.concat([bytes.subarray(0, 33), ...chunks, bytes.subarray(33)]);
  const partial = `${file}.partial`;
  fs.writeFileSync(partial, bytes);
  fs.renameSync(partial, file);
  return bytes.length;
}

/** Reads any PNG as 8-bit RGBA. */
export function readPng(file) {
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (error) {
    throw new InputError(`${file}: cannot open (${error.code})`);
  }
  try {
    const png = PNG.sync.read(bytes);
    return { width: png.width, height: png.height, rgba: png.data, bytes: bytes.length };
  } catch (error) {
    throw new InputError(`${file}: unreadable PNG (${error.message}); re-export the slice as PNG`);
  }
}
