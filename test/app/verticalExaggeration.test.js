import test from 'node:test';
import assert from 'node:assert/strict';
import { queryToState, stateToQuery, DEFAULT_STATE } from '../../src/app/urlState.js';
import { exaggerationOf, restretchCamera } from '../../src/app/verticalExaggeration.js';

test('the address keeps an exaggeration of 1 to 50, and none at 1', () => {
  assert.equal(DEFAULT_STATE.exaggerate, 1);
  assert.equal(queryToState('?exaggerate=10').state.exaggerate, 10);
  assert.equal(stateToQuery({ ...DEFAULT_STATE, exaggerate: 10 }), 'exaggerate=10');
  assert.equal(stateToQuery({ ...DEFAULT_STATE, exaggerate: 1 }), '');
  for (const bad of ['0', '51', 'x', '-3']) {
    const { state, problems } = queryToState(`?exaggerate=${bad}`);
    assert.equal(state.exaggerate, 1, bad);
    assert.match(problems.join('\n'), /^exaggerate=.* is not usable; using the default$/);
  }
});

test("the input's value is clamped to 1…50", () => {
  assert.equal(exaggerationOf('10'), 10);
  assert.equal(exaggerationOf('200'), 50);
  assert.equal(exaggerationOf('0.5'), 1);
  assert.equal(exaggerationOf(''), 1);
  assert.equal(exaggerationOf('2.345'), 2.35);
});

test('a camera keeps its place in the data when the heights stretch', () => {
  const camera = { eye: [10, 20, 30], target: [1, 2, 3], up: [0, 1, 0] };
  assert.deepEqual(restretchCamera(camera, 2, 10), {
    eye: [10, 100, 30],
    target: [1, 10, 3],
    up: [0, 1, 0],
  });
});
