// A measured value is printed to the precision it has: an exact float32 to 7 significant digits
// (its float64 copy's noise never shows, trailing zeros go), a value decoded from an 8-bit code
// to the decimals one code step needs.
import test from 'node:test';
import assert from 'node:assert/strict';
import { codeQuantum, decimalsFor, formatMeasured } from '../../src/shared/valueFormat.js';
import { decodeValue } from '../../src/shared/valueEncoding.js';
const valueText = (value, quantum) => formatMeasured(value, quantum, '');

test('an exact float32 value: 7 significant digits, trimmed', () => {
  assert.equal(formatMeasured(Math.fround(278.1234)), '278.1234');
  assert.equal(formatMeasured(Math.fround(277.1)), '277.1');
  assert.equal(formatMeasured(Math.fround(0.1)), '0.1');
  assert.equal(formatMeasured(300), '300');
  assert.equal(formatMeasured(Math.fround(-12.5)), '-12.5');
  assert.equal(formatMeasured(-0), '0');
  assert.equal(formatMeasured(Math.fround(1.5e-7)), '1.5e-7');
  assert.equal(formatMeasured(123456789), '1.234568e+8');
  // null and 0 (a constant field's step) both mean exact
  assert.equal(formatMeasured(Math.fround(278.1234), 0), '278.1234');
});

test("a value decoded from codes: one digit below its code's step", () => {
  // θ 277–280 K over 254 steps: 0.0118 K a code, three decimals
  assert.equal(formatMeasured(278.01234, 3 / 254), '278.012');
  assert.equal(formatMeasured(278.01234, 0.5), '278.01');
  assert.equal(formatMeasured(278.01234, 0.01), '278.012');
  assert.equal(formatMeasured(278.6, 5), '278.6');
  assert.equal(formatMeasured(278.6, 50), '279');
  assert.equal(formatMeasured(-0.0001, 0.01), '0.000');
});

test('a missing value says so, or is empty where a CSV reader takes that as missing', () => {
  assert.equal(formatMeasured(NaN), 'missing');
  assert.equal(formatMeasured(Infinity, 0.1), 'missing');
  assert.equal(formatMeasured(NaN, null, ''), '');
});

test("a code's step prints with one digit below its first", () => {
  assert.equal(decimalsFor(0.023), 3);
  assert.equal(decimalsFor(0.5), 2);
  assert.equal(decimalsFor(0.1), 2);
  assert.equal(decimalsFor(4), 1);
  assert.equal(decimalsFor(40), 0);
  assert.equal(decimalsFor(0), 0, 'a constant field');
  const range = [300.4289855957031, 306.40301513671875];
  assert.ok(Math.abs(codeQuantum(range) - 0.02352) < 1e-5);
  assert.equal(valueText(decodeValue(30, range), codeQuantum(range)), '301.111');
});

test('neighbouring codes print apart, each within a twentieth of a step', () => {
  for (const range of [
    [300.43, 306.4],
    [-5.479, 5.479],
    [0, 1e-6],
    [900, 1100],
  ]) {
    const quantum = codeQuantum(range);
    const printed = [];
    for (let code = 1; code <= 255; code++) {
      const value = decodeValue(code, range);
      const text = valueText(value, quantum);
      assert.ok(Math.abs(Number(text) - value) <= quantum / 20, `${text} for ${value}`);
      printed.push(text);
    }
    assert.equal(new Set(printed).size, 255, `${range}`);
  }
});

test('exact float32 values print with 7 significant digits; missing ones as empty', () => {
  assert.equal(valueText(301.11105983463796, null), '301.1111');
  assert.equal(valueText(Math.fround(0.1), null), '0.1');
  assert.equal(valueText(1.2345678e-9, null), '1.234568e-9');
  assert.equal(valueText(-1e-12, codeQuantum([0, 1])), '0.0000', 'no "-0"');
  assert.equal(valueText(NaN, null), '');
  assert.equal(valueText(Infinity, codeQuantum([0, 1])), '');
});
