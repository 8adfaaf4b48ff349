// Hostile frame sources for the tests of the readers' bounds (issue 21): a few bytes each that
// declare, or decompress to, far more than their array holds (a gzip bomb, a zstd frame declaring
// gigabytes, a chunk_shape of 10⁹, an LZ4 match of 10⁹ bytes in a Blosc frame, an NRRD header of
// 512³ voxels), and the Zarr stores and dataset frames that carry them.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';

/** gzip of `size` zero bytes (1 GiB is about 1 MB of gzip). */
export function gzipBomb(size = 2 ** 30) {
  return zlib.gzipSync(Buffer.alloc(size), { level: 9 });
}

/**
 * A zstd frame declaring and holding `size` zero bytes (1 GiB by default) in RLE blocks of
 * 128 KiB: 4 bytes a block, 32 KiB in all.
 */
export function zstdBomb(size = 2 ** 30) {
  const header = Buffer.alloc(4 + 1 + 8);
  header.writeUInt32LE(0xfd2fb528, 0);
  // frame content size of 8 bytes, single segment (no window descriptor), no checksum
  header[4] = 0xe0;
  header.writeBigUInt64LE(BigInt(size), 5);
  const each = 2 ** 17;
  const count = Math.ceil(size / each);
  const blocks = Buffer.alloc(4 * count);
  for (let b = 0; b < count; b++) {
    // 3 bytes of block header (last, type 1: RLE, regenerated size), then the byte repeated
    const field = (Math.min(each, size - b * each) << 3) | (1 << 1) | (b === count - 1 ? 1 : 0);
    blocks[4 * b] = field & 255;
    blocks[4 * b + 1] = (field >> 8) & 255;
    blocks[4 * b + 2] = field >> 16;
  }
  return Buffer.concat([header, blocks]);
}

/**
 * A Blosc frame (LZ4, no shuffle) of `nbytes` whose one block is an LZ4 stream of one literal and
 * then a match of about 255 × `extension` bytes, far past the block's end.
 */
export function bloscMatchBomb(nbytes, extension = 4 * 2 ** 20) {
  const stream = Buffer.alloc(1 + 1 + 2 + extension + 1, 255);
  // token: 1 literal, match length 15 + extension bytes
  stream[0] = 0x1f;
  stream[1] = 7;
  stream.writeUInt16LE(1, 2);
  stream[stream.length - 1] = 0;
  const header = Buffer.alloc(16 + 4 + 4);
  header[0] = 2;
  header[1] = 1;
  // flags: lz4 (1 << 5), not split into streams (0x10)
  header[2] = (1 << 5) | 0x10;
  header[3] = 1;
  header.writeUInt32LE(nbytes, 4);
  header.writeUInt32LE(nbytes, 8);
  header.writeUInt32LE(header.length + stream.length, 12);
  header.writeInt32LE(20, 16);
  header.writeInt32LE(stream.length, 20);
  return Buffer.concat([header, stream]);
}

/**
 * A Zarr v3 store at `folder`/NAME.zarr with consolidated metadata and one float32 variable
 * `theta` of `shape` (z, y, x), chunked by `chunkShape`, compressed by `codecs`, its chunk 0 the
 * bytes `chunk` (none when null). Returns the store's folder.
 */
export function bombStore(folder, name, { shape = [8, 8, 8], chunkShape = shape, codecs, chunk }) {
  const store = path.join(folder, `${name}.zarr`);
  const array = {
    zarr_format: 3,
    node_type: 'array',
    shape,
    data_type: 'float32',
    chunk_grid: { name: 'regular', configuration: { chunk_shape: chunkShape } },
    chunk_key_encoding: { name: 'default', configuration: { separator: '/' } },
    fill_value: 0,
    codecs: [{ name: 'bytes', configuration: { endian: 'little' } }, ...codecs],
    attributes: { units: 'K' },
    dimension_names: ['z', 'y', 'x'],
  };
  fs.mkdirSync(path.join(store, 'theta/c/0/0'), { recursive: true });
  const group = {
    zarr_format: 3,
    node_type: 'group',
    attributes: {},
    consolidated_metadata: { kind: 'inline', must_understand: false, metadata: { theta: array } },
  };
  fs.writeFileSync(path.join(store, 'zarr.json'), JSON.stringify(group));
  fs.writeFileSync(path.join(store, 'theta/zarr.json'), JSON.stringify(array));
  if (chunk) fs.writeFileSync(path.join(store, 'theta/c/0/0/0'), chunk);
  return store;
}

/** An NRRD file of uint8 `sizes`, gzip-encoded, its data `gzip` (a bomb or not). */
export function nrrdGzip(sizes, gzip) {
  const header = `NRRD0004\ntype: uint8\ndimension: 3\nsizes: ${sizes.join(' ')}\nencoding: gzip\n\n`;
  return Buffer.concat([Buffer.from(header, 'latin1'), gzip]);
}
