import test from 'node:test';
import assert from 'node:assert/strict';
import {
  STREAMLINE_DEFAULTS,
  STREAMLINE_LIMITS,
  streamlineOptions,
} from '../../../src/shared/flow/streamlineOptions.js';
import { parseConvertArguments } from '../../../tools/convert.js';

test('the defaults are within the limits', () => {
  assert.deepEqual(streamlineOptions(), { ...STREAMLINE_DEFAULTS });
});

test('absurd layouts are refused, naming the option and the limit', () => {
  const cases = [
    [{ count: 1e9 }, /count is 1000000000, over the limit of 100000 seeds/],
    [{ maxLines: 1e7 }, /maxLines is 10000000, over the limit of 10000 lines/],
    [{ step: 1e-9 }, /step is 1e-9, under the limit of 0.01 voxels/],
    [{ step: 1e6 }, /step is 1000000, over the limit of 10 voxels/],
    [{ maxLength: 1e12 }, /maxLength is 1000000000000, over the limit of 100000 voxels/],
    [{ maxLength: 5000, step: 0.01 }, /500000 steps a line, over the limit of 100000/],
    [{ separation: 1e-6 }, /separation is 0.000001, under the limit of 0.1 voxels/],
    [{ height: Infinity }, /height is Infinity, over the limit of 100000 metres/],
    [{ count: Infinity }, /count is Infinity, over the limit/],
  ];
  for (const [given, message] of cases) assert.throws(() => streamlineOptions(given), message);
  assert.equal(STREAMLINE_LIMITS.count.max, 100000);
});

test('the converter refuses absurd --seed-count, --step and --max-length with the limit', () => {
  const parse =
    (...flags) =>
    () =>
      parseConvertArguments(['--out', 'x', '--streamlines', ...flags]);
  assert.throws(parse('--seed-count', '1e9'), {
    name: 'InputError',
    message: /^--seed-count: count is 1000000000, over the limit of 100000 seeds/,
  });
  assert.throws(parse('--step', '0.000001'), {
    name: 'InputError',
    message: /^--step: step is 0.000001, under the limit of 0.01 voxels/,
  });
  assert.throws(parse('--max-length', '1e300'), {
    name: 'InputError',
    message: /^--max-length: maxLength is 1e\+300, over the limit of 100000 voxels/,
  });
  assert.throws(parse('--max-length', '90000', '--step', '0.1'), {
    message: /^--max-length: .*900000 steps a line, over the limit of 100000/,
  });
});
