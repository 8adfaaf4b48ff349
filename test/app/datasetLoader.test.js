// The one loader's address check and its refusal under a frame of another site: a dataset
// address is an http(s) folder, anything else is named and refused before anything is fetched.
import test from 'node:test';
import assert from 'node:assert/strict';
import { datasetUrl, framedByAnotherSite, loadDataset } from '../../src/app/datasetLoader.js';

const PAGE = 'http://localhost:5173/index.html';

test('a dataset address is an http(s) folder, else it is refused with what it is', () => {
  assert.equal(datasetUrl('datasets/sample', PAGE).href, 'http://localhost:5173/datasets/sample/');
  assert.equal(datasetUrl('https://data.example/run/', PAGE).href, 'https://data.example/run/');
  assert.throws(
    () => datasetUrl('javascript:alert(1)', PAGE),
    /Cannot open the dataset "javascript:alert\(1\)": a dataset address is an http\(s\) folder \(this one is javascript:\)/,
  );
  assert.throws(() => datasetUrl('data:text/html,<b>x</b>', PAGE), /this one is data:/);
  assert.throws(() => datasetUrl('http://[::1', PAGE), /is not a web address/);
  // a name with a newline or quote is shown escaped
  assert.throws(() => datasetUrl('javascript:"\n', PAGE), /"javascript:\\"\\n"/);
});

test('a page framed by another site refuses a dataset of another site instead of asking', async () => {
  const top = { location: { origin: 'https://evil.example' } };
  const framed = { top, self: {}, location: { origin: 'http://localhost:5173' } };
  assert.equal(framedByAnotherSite(framed), true);
  assert.equal(framedByAnotherSite({ top: null, self: null }), false);
  let asked = false;
  await assert.rejects(
    loadDataset(new URL('https://data.example/run/'), {
      pageOrigin: 'http://localhost:5173',
      framed: true,
      confirm: async () => (asked = true),
    }),
    /this page is shown inside another site's page/,
  );
  assert.equal(asked, false);
});
