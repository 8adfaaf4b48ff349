// The probe's words: what was hit and by which rule, the value to its precision, the position in
// metres (never voxel indices) and, with a CRS, on the map.
import test from 'node:test';
import assert from 'node:assert/strict';
import { probeLines, positionLabel } from '../../src/app/probeText.js';

const grid = { dimensions: [20, 20, 61], spacing: [2, 2, 2], origin: [3455249, 5424815, 4] };
const dataset = { grid: { ...grid, crs: 'EPSG:31467' } };
const base = { position: [10, 14.5, 3], time: '10:00:00', voxel: [5, 7, 1] };

test('a voxel of the volume: its exact value, the rule, metres and the map', () => {
  const lines = probeLines(
    {
      ...base,
      kind: 'volume',
      rule: 'ground',
      variable: 'theta',
      value: Math.fround(278.123456),
      units: 'K',
      quantum: null,
    },
    dataset,
  );
  assert.deepEqual(lines, [
    'theta = 278.1234 K',
    'the lowest air above the ground where the ray meets it',
    'at x 10.0 m, y 14.5 m, 3.0 m above the ground',
    'map 3455259.0, 5424829.5, 7.0 (EPSG:31467)',
    '10:00:00',
  ]);
  assert.ok(!lines.some((line) => /5, 7, 1|voxel/.test(line)), 'no voxel indices');
});

test('codes: the step said; a section, a building, the ground; no CRS, no map', () => {
  const plain = { grid: { ...grid, crs: null } };
  const [value] = probeLines(
    {
      ...base,
      kind: 'volume',
      rule: 'opacity',
      variable: 't',
      value: 278.0123,
      units: 'K',
      quantum: 3 / 254,
    },
    plain,
  );
  assert.equal(value, 't = 278.012 K (8-bit codes, step 0.01181102)');
  const section = probeLines(
    {
      ...base,
      kind: 'section',
      section: 'horizontal',
      variable: 't',
      value: 279,
      units: 'K',
      quantum: null,
    },
    plain,
  );
  assert.deepEqual(section.slice(0, 2), ['t = 279 K', 'on the horizontal section at 3.0 m']);
  const vertical = probeLines(
    {
      ...base,
      kind: 'section',
      section: 'vertical',
      axis: 1,
      variable: 't',
      value: 279,
      units: 'K',
      quantum: null,
    },
    plain,
  );
  assert.equal(vertical[1], 'on the vertical section at y = 14.5 m');
  const building = probeLines({ ...base, kind: 'building', id: '3', height: 20 }, plain);
  assert.deepEqual(building, [
    'building 3, 20 m high',
    `at ${positionLabel(base.position)}`,
    '10:00:00',
  ]);
  assert.equal(
    probeLines({ ...base, kind: 'building', id: null, height: null }, plain)[0],
    'building (no id)',
  );
  assert.match(probeLines({ ...base, kind: 'ground' }, plain)[0], /^the ground/);
  assert.match(probeLines(null, plain)[0], /^Nothing there/);
});
