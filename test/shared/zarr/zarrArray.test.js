// The Zarr v3 reader on arrays written here by hand (zarr.json, gzip chunks): a volume assembled
// from chunks that overhang the array's edges, a chunk never written read as the fill value,
// big-endian floats, and unknown codecs named.
import test from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import { openZarrArray } from '../../../src/shared/zarr/zarrArray.js';

/** An in-memory store: path → bytes, and its reader. */
function store(files) {
  return async (url) => files.get(url) ?? null;
}

function array(shape, chunks, { type = 'uint8', gzip = true, endian = 'little', fill = 0 } = {}) {
  const bytes = { name: 'bytes', configuration: { endian } };
  return {
    zarr_format: 3,
    node_type: 'array',
    shape,
    data_type: type,
    chunk_grid: { name: 'regular', configuration: { chunk_shape: chunks } },
    chunk_key_encoding: { name: 'default', configuration: { separator: '/' } },
    fill_value: fill,
    codecs: gzip ? [bytes, { name: 'gzip', configuration: { level: 5 } }] : [bytes],
    dimension_names: ['t', 'z', 'y', 'x'].slice(4 - shape.length),
  };
}

/** Writes the chunks of values f(t, z, y, x) of an array (full chunks, padded with 0). */
function chunksOf(meta, f, { skip = () => false } = {}) {
  const files = new Map([['s/a/zarr.json', Buffer.from(JSON.stringify(meta))]]);
  const [nt, nz, ny, nx] = meta.shape;
  const [ct, cz, cy, cx] = meta.chunk_grid.configuration.chunk_shape;
  for (let bt = 0; bt * ct < nt; bt++)
    for (let bz = 0; bz * cz < nz; bz++)
      for (let by = 0; by * cy < ny; by++)
        for (let bx = 0; bx * cx < nx; bx++) {
          if (skip([bt, bz, by, bx])) continue;
          const values = new Uint8Array(ct * cz * cy * cx);
          let n = 0;
          for (let t = 0; t < ct; t++)
            for (let z = 0; z < cz; z++)
              for (let y = 0; y < cy; y++)
                for (let x = 0; x < cx; x++, n++) {
                  const at = [bt * ct + t, bz * cz + z, by * cy + y, bx * cx + x];
                  values[n] = at.every((v, a) => v < meta.shape[a]) ? f(...at) : 0;
                }
          files.set(`s/a/c/${bt}/${bz}/${by}/${bx}`, zlib.gzipSync(values));
        }
  return files;
}

test('a frame of a bricked array comes back whole, edges and all', async () => {
  const meta = array([3, 5, 6, 7], [1, 2, 4, 4]);
  const f = (t, z, y, x) => (t * 50 + z * 9 + y * 3 + x) % 256;
  const a = await openZarrArray('s/a', { read: store(chunksOf(meta, f)) });
  const volume = await a.volume([2]);
  assert.equal(volume.length, 5 * 6 * 7);
  for (let z = 0; z < 5; z++)
    for (let y = 0; y < 6; y++)
      for (let x = 0; x < 7; x++) assert.equal(volume[(z * 6 + y) * 7 + x], f(2, z, y, x));
});

test('a chunk never written is the fill value', async () => {
  const meta = array([1, 4, 4, 4], [1, 2, 2, 2], { fill: 7 });
  const files = chunksOf(meta, () => 1, { skip: ([, bz, by, bx]) => bz + by + bx === 0 });
  const a = await openZarrArray('s/a', { read: store(files) });
  const volume = await a.volume([0]);
  assert.equal(volume[0], 7, 'the missing chunk');
  assert.equal(volume[63], 1, 'a written one');
});

test('big-endian floats without compression', async () => {
  const meta = array([2, 2], [2, 2], { type: 'float32', gzip: false, endian: 'big' });
  const values = Buffer.alloc(16);
  [1.5, -2, 300.25, 0].forEach((v, n) => values.writeFloatBE(v, 4 * n));
  const files = new Map([
    ['s/a/zarr.json', Buffer.from(JSON.stringify(meta))],
    ['s/a/c/0/0', values],
  ]);
  const a = await openZarrArray('s/a', { read: store(files) });
  assert.deepEqual(Array.from(await a.chunk([0, 0])), [1.5, -2, 300.25, 0]);
});

test('what cannot be read is named', async () => {
  const meta = {
    ...array([1, 1, 1, 1], [1, 1, 1, 1]),
    codecs: [{ name: 'sharding_indexed' }],
  };
  const files = new Map([['s/a/zarr.json', Buffer.from(JSON.stringify(meta))]]);
  await assert.rejects(
    openZarrArray('s/a', { read: store(files) }),
    /codec "sharding_indexed" is not read/,
  );
  await assert.rejects(
    openZarrArray('s/b', { read: store(files) }),
    /s\/b: no zarr.json or .zarray/,
  );
});
