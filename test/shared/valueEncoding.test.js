import test from 'node:test';
import assert from 'node:assert/strict';
import {
  decodeValue,
  encodeScalarField,
  encodeValue,
  encodeVectorField,
  quantisationError,
} from '../../src/shared/valueEncoding.js';

const range = [298, 313];

test('the ends of the range are codes 1 and 255, missing is 0', () => {
  assert.equal(encodeValue(298, range), 1);
  assert.equal(encodeValue(313, range), 255);
  assert.equal(encodeValue(NaN, range), 0);
  assert.equal(decodeValue(1, range), 298);
  assert.equal(decodeValue(255, range), 313);
  assert.ok(Number.isNaN(decodeValue(0, range)));
});

test('code c stands for range[0] + (c - 1) (range[1] - range[0]) / 254', () => {
  for (let code = 1; code <= 255; code++) {
    assert.equal(decodeValue(code, range), 298 + ((code - 1) * 15) / 254);
    assert.equal(encodeValue(decodeValue(code, range), range), code);
  }
});

test('a round trip is off by at most half a code step', () => {
  const values = Float32Array.from({ length: 1000 }, (_, n) => 298 + (15 * n) / 999);
  const { codes } = encodeScalarField(values, range);
  for (let n = 0; n < values.length; n++) {
    assert.ok(
      Math.abs(decodeValue(codes[n], range) - values[n]) <= quantisationError(range) + 1e-9,
    );
  }
});

test('values outside the range are clamped and counted; missing values are counted', () => {
  const result = encodeScalarField(Float32Array.of(290, 300, NaN, 320, 330, 313), range);
  assert.deepEqual(Array.from(result.codes), [1, encodeValue(300, range), 0, 255, 255, 255]);
  assert.deepEqual([result.below, result.above, result.missing], [1, 2, 1]);
});

test('a constant range codes everything as 1 and decodes it back', () => {
  const { codes } = encodeScalarField(Float32Array.of(5, 5, NaN), [5, 5]);
  assert.deepEqual(Array.from(codes), [1, 1, 0]);
  assert.equal(decodeValue(1, [5, 5]), 5);
});

test('vectors code each component over one range; any missing component marks the voxel', () => {
  const wind = [-12, 12];
  const u = Float32Array.of(0, 12, -12, NaN);
  const v = Float32Array.of(0, -12, 3, 1);
  const w = Float32Array.of(0, 0, 20, 1);
  const { codes, above, missing } = encodeVectorField([u, v, w], wind);
  assert.deepEqual(Array.from(codes.subarray(0, 3)), [128, 128, 128]);
  assert.deepEqual(Array.from(codes.subarray(3, 6)), [255, 1, 128]);
  assert.deepEqual(Array.from(codes.subarray(6, 9)), [1, encodeValue(3, wind), 255]);
  assert.deepEqual(Array.from(codes.subarray(9, 12)), [0, 0, 0]);
  assert.equal(above, 1);
  assert.equal(missing, 1);
});

test('two-component vectors put the code of zero in blue', () => {
  const { codes } = encodeVectorField([Float32Array.of(6), Float32Array.of(-6)], [-12, 12]);
  assert.equal(decodeValue(codes[2], [-12, 12]), 0);
});

test('non-finite values are missing: code 0, counted, never a range end', async () => {
  const { finiteSummary } = await import('../../src/shared/valueEncoding.js');
  assert.equal(encodeValue(Infinity, range), 0);
  assert.equal(encodeValue(-Infinity, range), 0);
  const scalar = encodeScalarField(Float32Array.of(300, Infinity, -Infinity, NaN), range);
  assert.deepEqual([...scalar.codes], [encodeValue(300, range), 0, 0, 0]);
  assert.equal(scalar.missing, 3);
  assert.equal(scalar.above + scalar.below, 0);
  const vector = encodeVectorField([Float32Array.of(1, Infinity), Float32Array.of(1, 1)], [-2, 2]);
  assert.deepEqual([...vector.codes.subarray(3)], [0, 0, 0]);
  const values = Float32Array.of(1, Math.fround(1e39), 2, NaN, -Infinity);
  assert.deepEqual(finiteSummary(values), { min: 1, max: 2, missing: 3, nonFinite: 2 });
  assert.ok(Number.isNaN(values[1]) && Number.isNaN(values[4]));
});
