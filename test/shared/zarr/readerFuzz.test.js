// Fuzzing the page's frame readers (issue 21): corrupted zarr.json (truncated, bytes flipped,
// numbers made extreme, keys of the wrong kind, a sharded array), corrupted chunks of every codec
// (truncated, flipped, another codec's bytes) and corrupted NRRD headers and data. Every case
// ends in the values or in an Error whose message names the file; never a TypeError, a
// RangeError, an allocation past the bounds (frameBounds.js) or a hang.
import test from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import { openZarrArray } from '../../../src/shared/zarr/zarrArray.js';
import { readNrrd } from '../../../src/shared/nrrd.js';
import { seededRandom } from '../../../src/shared/seededRandom.js';
import { bloscMatchBomb, zstdBomb } from '../../helpers/bombs.js';

const random = seededRandom(21);
const SHAPE = [4, 6, 8];
const VALUES = Float32Array.from({ length: 4 * 6 * 8 }, (_, n) => 280 + n / 10);
const RAW = new Uint8Array(VALUES.buffer);

const ARRAY = {
  zarr_format: 3,
  node_type: 'array',
  shape: SHAPE,
  data_type: 'float32',
  chunk_grid: { name: 'regular', configuration: { chunk_shape: SHAPE } },
  chunk_key_encoding: { name: 'default', configuration: { separator: '/' } },
  fill_value: 0,
  codecs: [{ name: 'bytes', configuration: { endian: 'little' } }],
  attributes: {},
};

/** A store of one array (its zarr.json text and chunk bytes) read from memory. */
function reader(metadata, chunk) {
  const files = new Map([
    ['mem/a/zarr.json', typeof metadata === 'string' ? Buffer.from(metadata) : metadata],
    ['mem/a/c/0/0/0', chunk],
  ]);
  return (url) => Promise.resolve(files.get(url) ? new Uint8Array(files.get(url)) : null);
}

/** Resolves to 'read' or to the error's message; fails on an error of the wrong kind. */
async function outcome(metadata, chunk) {
  try {
    const array = await openZarrArray('mem/a', { read: reader(metadata, chunk) });
    const values = await array.volume();
    assert.ok(values.length <= 2 ** 24, 'no more values than the bounds allow');
    return 'read';
  } catch (error) {
    assert.ok(
      !(error instanceof TypeError || error instanceof RangeError),
      `a raw ${error.name}: ${error.message}`,
    );
    assert.match(error.message, /mem\/a/, 'the message names the file');
    return error.message;
  }
}

const flipped = (bytes, count) => {
  const copy = Buffer.from(bytes);
  for (let n = 0; n < count; n++)
    copy[Math.floor(random() * copy.length)] ^= 1 + Math.floor(random() * 255);
  return copy;
};
const truncated = (bytes) =>
  [1, 8, Math.floor(bytes.length / 2), bytes.length - 1].map((at) => bytes.subarray(0, at));

const CODECS = {
  raw: { codecs: [], encode: (raw) => Buffer.from(raw) },
  gzip: {
    codecs: [{ name: 'gzip', configuration: { level: 5 } }],
    encode: (raw) => zlib.gzipSync(raw),
  },
  zlib: {
    codecs: [{ name: 'zlib', configuration: { level: 5 } }],
    encode: (raw) => zlib.deflateSync(raw),
  },
  zstd: {
    codecs: [{ name: 'zstd', configuration: { level: 0 } }],
    encode: () => zstdBomb(RAW.length),
  },
  blosc: {
    codecs: [{ name: 'blosc', configuration: { cname: 'lz4' } }],
    encode: () => bloscMatchBomb(RAW.length, 0),
  },
};

test('corrupted zarr.json ends in a message naming it', async () => {
  const text = JSON.stringify(ARRAY);
  const cases = [
    ...truncated(Buffer.from(text)),
    ...Array.from({ length: 40 }, () => flipped(Buffer.from(text), 2)),
  ];
  const edits = [
    (m) => (m.shape = [4, 6]),
    (m) => (m.shape = [4, -6, 8]),
    (m) => (m.shape = 'big'),
    (m) => (m.shape = [1e300, 1, 1]),
    (m) => (m.chunk_grid.configuration.chunk_shape = [1024, 1024, 1024]),
    (m) => (m.chunk_grid.configuration.chunk_shape = [0, 6, 8]),
    (m) => (m.chunk_grid.configuration.chunk_shape = [4.5, 6, 8]),
    (m) => (m.chunk_grid.configuration.chunk_shape = null),
    (m) => delete m.chunk_grid.configuration,
    (m) => (m.chunk_grid = { name: 'rectilinear' }),
    (m) => (m.data_type = 'complex128'),
    (m) => (m.codecs = [{ name: 'sharding_indexed', configuration: { chunk_shape: [2, 2, 2] } }]),
    (m) => (m.codecs = [{ name: 'bytes' }, { name: 'lzma' }]),
    (m) => (m.zarr_format = 2),
    (m) => (m.fill_value = { toString: 1 }),
  ];
  for (const edit of edits) {
    const metadata = structuredClone(ARRAY);
    edit(metadata);
    cases.push(Buffer.from(JSON.stringify(metadata)));
  }
  const outcomes = [];
  for (const metadata of cases) outcomes.push(await outcome(metadata, Buffer.from(RAW)));
  // the edits that cannot be read are refused, each with its reason
  const refused = outcomes.slice(-edits.length);
  assert.match(refused[4], /a chunk of 1024 × 1024 × 1024 would decode to 4 GiB/);
  assert.match(refused[11], /codec "sharding_indexed" is not read/);
  assert.ok(
    refused.slice(0, 12).every((result) => result !== 'read'),
    refused.join('\n'),
  );
});

test('corrupted chunks of every codec end in a message naming the chunk', async () => {
  for (const [name, { codecs, encode }] of Object.entries(CODECS)) {
    const metadata = Buffer.from(
      JSON.stringify({ ...ARRAY, codecs: [...ARRAY.codecs, ...codecs] }),
    );
    const good = encode(RAW);
    const variants = [...truncated(good), ...Array.from({ length: 30 }, () => flipped(good, 3))];
    // another codec's bytes
    variants.push(zlib.gzipSync(RAW), zstdBomb(RAW.length * 4), bloscMatchBomb(RAW.length * 2));
    for (const chunk of variants) {
      const result = await outcome(metadata, chunk);
      if (result !== 'read') assert.match(result, /mem\/a\/c\/0\/0\/0/, `${name}: ${result}`);
    }
    if (name === 'raw' || name === 'gzip' || name === 'zlib')
      assert.equal(await outcome(metadata, good), 'read', `${name}: the good chunk reads`);
  }
});

test('corrupted NRRD headers and data end in a message naming the file', async () => {
  const data = zlib.gzipSync(Buffer.alloc(8 * 8 * 8, 7));
  const header = (fields) => Buffer.from(`NRRD0004\n${fields}\n\n`, 'latin1');
  const good = 'type: uint8\ndimension: 3\nsizes: 8 8 8\nencoding: gzip';
  const files = [
    Buffer.concat([header(good), data]),
    ...truncated(Buffer.concat([header(good), data])),
    ...Array.from({ length: 30 }, () => flipped(Buffer.concat([header(good), data]), 2)),
  ];
  for (const fields of [
    'type: uint8\ndimension: 3\nsizes: 99999 99999 99999\nencoding: gzip',
    'type: double\ndimension: 3\nsizes: 512 512 512\nencoding: raw',
    'type: uint8\ndimension: 3\nsizes: 8 8\nencoding: gzip',
    'type: uint8\ndimension: 3\nsizes: 8 -8 8\nencoding: gzip',
    'type: uint8\ndimension: 2\nsizes: 8 8\nencoding: gzip',
    'type: quaternion\ndimension: 3\nsizes: 8 8 8\nencoding: gzip',
    'type: uint8\ndimension: 3\nsizes: 8 8 8\nencoding: bzip2',
    'type: uint8\ndimension: 3\nsizes: 8 8 8\nencoding: gzip\ndata file: other.raw',
    'type: uint8\ndimension: 3\nsizes: 64 64 64\nencoding: gzip',
  ])
    files.push(Buffer.concat([header(fields), data]));
  // a gzip bomb under a small header
  files.push(Buffer.concat([header(good), zlib.gzipSync(Buffer.alloc(2 ** 24))]));
  let read = 0;
  for (const file of files) {
    const bytes = new Uint8Array(file).buffer;
    try {
      const volume = await readNrrd(bytes, 'mem/volume.nrrd');
      assert.ok(volume.values.length <= 2 ** 26);
      read++;
    } catch (error) {
      assert.ok(
        !(error instanceof TypeError || error instanceof RangeError),
        `${error.name}: ${error.message}`,
      );
      assert.match(error.message, /mem\/volume\.nrrd/);
    }
  }
  assert.ok(read >= 1, 'the good file reads');
});
