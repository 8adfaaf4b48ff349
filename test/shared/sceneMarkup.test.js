// The scene markup's first view and its grid frame's vertical scale (the viewer's framing and
// exaggeration); the benchmark's whole-box view stays the standard one of ../shared/bench/peers.
import test from 'node:test';
import assert from 'node:assert/strict';
import { datasetOverview, datasetSceneMarkup, sceneBox } from '../../src/shared/sceneMarkup.js';
import { overviewViewpoint } from '../../src/shared/viewpoint.js';

const palm = {
  name: 'PALM',
  grid: { dimensions: [20, 20, 61], spacing: [2, 2, 2], origin: [0, 0, 0] },
  buildingsExtent: [0, 0, 0, 40, 40, 40],
  atlas: { numberOfSlices: 61, slicesOverX: 8, slicesOverY: 8 },
  variables: {
    theta: { kind: 'scalar', units: 'K', range: [277, 278], frames: ['theta/000.png'] },
  },
  times: [0],
};

test("the 'box' overview is the bench's standard view of the whole grid", () => {
  const box = sceneBox(palm);
  const standard = overviewViewpoint(box.min, box.max, 4 / 3);
  const overview = datasetOverview(palm, 4 / 3);
  assert.deepEqual(overview.position, standard.position);
  assert.equal(overview.zNear, standard.distance / 50);
  assert.equal(overview.zFar, standard.distance * 3);
});

test("the 'region' overview looks at the buildings' air, nearer, its far plane past the whole box", () => {
  const whole = datasetOverview(palm, 4 / 3);
  const region = datasetOverview(palm, 4 / 3, { framing: 'region' });
  // the region 40 × 40 × 80 m: its centre 40 m up (the world's y), not the box's 61 m
  assert.deepEqual(region.centre.map(Math.round), [20, 40, -20]);
  assert.ok(region.distance < 0.8 * whole.distance, `${region.distance} vs ${whole.distance}`);
  assert.ok(region.zFar >= whole.distance * 3);
  assert.deepEqual(region.frames, { min: [0, 0, -40], max: [40, 80, 0] });
});

test('an exaggeration stretches the framed heights and the grid frame, nothing else', () => {
  const stretched = datasetOverview(palm, 4 / 3, { framing: 'region', exaggerate: 10 });
  assert.deepEqual(stretched.frames, { min: [0, 0, -40], max: [40, 800, 0] });
  const markup = datasetSceneMarkup(palm, 'https://example.org/palm/', { exaggerate: 10 });
  assert.match(markup, /<transform id="grid-frame" rotation="0 0 1 0" scale="1 1 10">/);
  assert.doesNotMatch(datasetSceneMarkup(palm, 'https://example.org/palm/'), /scale=/);
  assert.throws(() => datasetSceneMarkup(palm, '/', { exaggerate: '2"><script' }), TypeError);
});
