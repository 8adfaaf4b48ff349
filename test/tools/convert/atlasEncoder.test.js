import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { atlasBands, encodeAtlasPng } from '../../../tools/convert/atlasEncoder.js';
import { writePngStream } from '../../../tools/io/pngStream.js';
import { readPng, writePng } from '../../../tools/io/pngFile.js';
import { atlasLayout, packAtlas } from '../../../src/shared/atlasLayout.js';
import { encodeScalarField, encodeVectorField } from '../../../src/shared/valueEncoding.js';
import { temporaryFolder } from '../../helpers/temporary.js';

const folder = temporaryFolder();

/** The tEXt chunks of a PNG file, keyword → text. */
function textChunks(file) {
  const bytes = fs.readFileSync(file);
  const text = {};
  for (let at = 8; at < bytes.length;) {
    const length = bytes.readUInt32BE(at);
    const type = bytes.toString('latin1', at + 4, at + 8);
    if (type === 'tEXt') {
      const body = bytes.subarray(at + 8, at + 8 + length);
      const nul = body.indexOf(0);
      text[body.toString('latin1', 0, nul)] = body.toString('latin1', nul + 1);
    }
    at += 12 + length;
  }
  return text;
}

/** The decoded pixels of a PNG and its size. */
function decoded(file) {
  const { width, height, rgba } = readPng(file);
  return { width, height, rgba: Buffer.from(rgba) };
}

for (const channels of [1, 3]) {
  test(`a PNG written in bands of rows decodes as writePng's (${channels} channel(s))`, async () => {
    const [width, height] = [37, 23];
    const pixels = new Uint8Array(width * height * channels);
    for (let n = 0; n < pixels.length; n++) pixels[n] = (n * 7919) % 256;
    const text = { 'canyon:atlas': '{"a":1}', 'canyon:variable': '{"name":"θ"}' };
    const whole = path.join(folder, `whole${channels}.png`);
    const banded = path.join(folder, `banded${channels}.png`);
    writePng(whole, pixels, width, height, channels, text);
    const rowBytes = width * channels;
    // rows 0-4, 5-9, 10 and 11-22
    function* bands() {
      for (const [start, end] of [
        [0, 5],
        [5, 10],
        [10, 11],
        [11, 23],
      ])
        yield pixels.slice(start * rowBytes, end * rowBytes);
    }
    const bytes = await writePngStream(banded, { width, height, channels, text }, bands());
    assert.equal(bytes, fs.statSync(banded).size);
    assert.deepEqual(decoded(banded), decoded(whole));
    assert.deepEqual(textChunks(banded), textChunks(whole));
    assert.equal(fs.readFileSync(banded)[25], fs.readFileSync(whole)[25], 'colour type');
  });
}

test('bands cover each row of tiles, cut into runs of rows', () => {
  const layout = atlasLayout([4, 5, 7]);
  const bands = atlasBands(layout, 2 * layout.slicesOverX * 4);
  assert.equal(bands.length, layout.slicesOverY * 3);
  assert.deepEqual(
    bands.slice(0, 3).map(({ j0, j1 }) => [j0, j1]),
    [
      [0, 2],
      [2, 4],
      [4, 5],
    ],
  );
  assert.deepEqual(bands.at(-1).slices, [layout.slicesOverX * (layout.slicesOverY - 1), 7]);
});

/** Writes float32 voxel-order raw files and returns their paths and the arrays. */
function rawFields(dimensions, count, seed) {
  const [nx, ny, nz] = dimensions;
  return Array.from({ length: count }, (_, c) => {
    const values = new Float32Array(nx * ny * nz);
    for (let n = 0; n < values.length; n++) {
      values[n] = Math.sin(n * 0.37 + c + seed) * 12;
      if ((n + c) % 17 === 0) values[n] = NaN;
    }
    const file = path.join(folder, `raw-${seed}-${c}.f32`);
    fs.writeFileSync(file, values);
    return { file, values };
  });
}

for (const [kind, count] of [
  ['scalar', 1],
  ['vector', 2],
  ['vector', 3],
]) {
  test(`an atlas encoded in bands from raw files has the pixels of the whole-frame path (${kind}, ${count})`, async () => {
    // 7 slices: the last row of tiles has an empty tile, which stays 0
    const dimensions = [5, 4, 7];
    const layout = atlasLayout(dimensions);
    const channels = kind === 'vector' ? 3 : 1;
    const fields = rawFields(dimensions, count, count);
    const range = [-10, 10];
    const text = { 'canyon:atlas': JSON.stringify(layout) };
    const reference = path.join(folder, `reference-${kind}${count}.png`);
    const encoded =
      kind === 'vector'
        ? encodeVectorField(
            fields.map(({ values }) => values),
            range,
          )
        : encodeScalarField(fields[0].values, range);
    writePng(
      reference,
      packAtlas(encoded.codes, layout, channels),
      layout.width,
      layout.height,
      channels,
      text,
    );
    for (const bandVoxels of [1, 13, 2 ** 20]) {
      const pngFile = path.join(folder, `banded-${kind}${count}-${bandVoxels}.png`);
      const result = await encodeAtlasPng(
        { rawFiles: fields.map(({ file }) => file), kind, range, layout, pngFile, text },
        bandVoxels,
      );
      assert.deepEqual(decoded(pngFile), decoded(reference), `bands of ${bandVoxels}`);
      assert.deepEqual(textChunks(pngFile), textChunks(reference));
      assert.deepEqual(
        [result.below, result.above, result.missing],
        [encoded.below, encoded.above, encoded.missing],
      );
      assert.equal(result.bytes, fs.statSync(pngFile).size);
    }
  });
}
