import test from 'node:test';
import assert from 'node:assert/strict';
import {
  DEFAULT_STATE,
  decodePoints,
  encodePoints,
  queryToState,
  stateToQuery,
} from '../../src/app/urlState.js';

const points = Array.from({ length: 18 }, (_, n) => [n * 10, 255 - n, 7, n * 15]);

test('a state survives the address: dataset, time, function, window, camera, layers', () => {
  const state = {
    ...DEFAULT_STATE,
    dataset: 'https://example.org/runs/madrid/',
    variable: 'temperature',
    time: 3.5,
    points,
    window: [64, 128],
    opacity: 0.25,
    light: 1.4,
    camera: { eye: [1, 2, 3.25], target: [4, 5, 6], up: [0, 1, 0] },
    hidden: ['buildings'],
    seeding: { kind: 'grid', height: 1.5, count: 300, separation: 10 },
  };
  const { state: back, problems } = queryToState(`?${stateToQuery(state)}`);
  assert.deepEqual(problems, []);
  assert.deepEqual(back, state);
});

test('defaults stay out of the address', () => {
  assert.equal(stateToQuery(DEFAULT_STATE), '');
  assert.deepEqual(queryToState('').state, { ...DEFAULT_STATE, hidden: [] });
});

test('points round-trip as hex; a damaged link opens with defaults and says what was wrong', () => {
  assert.deepEqual(decodePoints(encodePoints(points)), points);
  const { state, problems } = queryToState(
    '?tf=zz&window=9,3&opacity=-1&camera=1,2&t=x&seeds=spiral,1,1,1',
  );
  assert.equal(state.points, null);
  assert.deepEqual(state.window, DEFAULT_STATE.window);
  assert.equal(state.opacity, DEFAULT_STATE.opacity);
  assert.equal(state.camera, null);
  assert.equal(state.seeding, null);
  assert.equal(problems.length, 6);
  assert.match(problems.join('\n'), /tf= must be 18 colours of 8 hex digits/);
  assert.match(problems.join('\n'), /window=9,3 is not "low,high" codes/);
});

test('a camera that cannot look (eye on target, no up, up along the view) falls back to the overview', () => {
  for (const camera of [
    '0,0,0,0,0,0,0,0,0',
    '1,2,3,1,2,3,0,0,1',
    '0,0,0,0,0,5,0,0,0',
    '0,0,0,0,0,5,0,0,2',
  ]) {
    const { state, problems } = queryToState(`?camera=${camera}`);
    assert.equal(state.camera, null, camera);
    assert.match(problems.join('\n'), /camera= has its eye on its target, or an up along the view/);
  }
  assert.deepEqual(queryToState('?camera=0,0,0,0,0,5,0,1,0').state.camera, {
    eye: [0, 0, 0],
    target: [0, 0, 5],
    up: [0, 1, 0],
  });
});

test('a link asking for more seeds than the viewer integrates is capped, with a warning', () => {
  const { state, problems } = queryToState('?seeds=random,5000,1000000000,0.001');
  assert.deepEqual(state.seeding, { kind: 'random', height: 1000, count: 2000, separation: 1 });
  assert.equal(problems.length, 3);
  assert.match(
    problems[1],
    /^seeds: count 1000000000 is beyond the viewer's 1\.\.2000; using 2000$/,
  );
});

test('the section height round-trips, and a bad one is reported', () => {
  const { state } = queryToState('?section=2');
  assert.equal(state.section, 2);
  assert.equal(stateToQuery({ ...DEFAULT_STATE, section: 1.5 }), 'section=1.5');
  const bad = queryToState('?section=-3');
  assert.equal(bad.state.section, null);
  assert.match(bad.problems[0], /section=-3 is not a height in metres/);
});

test('the vertical section round-trips, and a bad one is reported', () => {
  assert.deepEqual(queryToState('?vsection=y:120.5').state.vsection, { axis: 'y', at: 120.5 });
  assert.equal(
    stateToQuery({ ...DEFAULT_STATE, vsection: { axis: 'x', at: 12 } }),
    'vsection=x%3A12',
  );
  const bad = queryToState('?vsection=z:3');
  assert.equal(bad.state.vsection, null);
  assert.match(bad.problems[0], /vsection=z:3 is not "x:METRES" or "y:METRES"/);
});
