// A viewer panel is one module and one line of the registry (src/app/panels/index.js): a note
// panel, written here in test code only and added to PANELS before the viewer starts, mounts
// after the viewer's own panels with its fieldset last in the side panel, hears the time
// slider's 'frame' events and the probe's 'probe' events, and its address key is read when the
// page opens and written when it changes, beside the viewer's own keys.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { viewerDrawn } from '../helpers/viewerPage.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { PANELS } from '../../src/app/panels/index.js';

// runs in the page before its scripts: the note panel, last in the registry
function addNotePanel() {
  globalThis.notePanelReady = import('/src/app/panels/index.js').then(({ PANELS }) => {
    PANELS.push({
      name: 'note',
      keys: [
        {
          name: 'note',
          defaults: { note: '' },
          parse(query, state) {
            if (query.has('note')) state.note = query.get('note');
          },
          format: ({ note }) => (note ? [['note', note]] : []),
        },
      ],
      mount(context) {
        context.sidebar.insertAdjacentHTML(
          'beforeend',
          '<fieldset id="note-box"><legend>Note</legend><input id="note-text" /></fieldset>',
        );
        const input = document.getElementById('note-text');
        input.value = context.state.note;
        input.addEventListener('change', () => {
          context.current.note = input.value;
          context.share();
        });
        const heard = { before: Object.keys(context.panels), frames: [], probes: [] };
        context.on('frame', (frame) => heard.frames.push(frame));
        context.on('probe', (result) => heard.probes.push(result?.kind ?? null));
        globalThis.notePanel = heard;
        return heard;
      },
    });
  });
}

async function drag(page, selector, dx) {
  const box = await (await page.$(selector)).boundingBox();
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y, { steps: 4 });
  await page.mouse.move(x + dx, y, { steps: 4 });
  await page.mouse.up();
}

test(
  'a panel added in test code mounts, hears the time and the probe, and keeps its key in the address',
  { skip: browserSkip, timeout: 300000 },
  async () => {
    const folder = path.join(REPOSITORY, `public/datasets/.panels-${process.pid}`);
    fs.rmSync(folder, { recursive: true, force: true });
    fs.mkdirSync(folder, { recursive: true });
    process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
    smallDatasetVariants(folder, 3);
    const vite = await startVite();
    const browser = await launchBrowser();
    try {
      const page = await browser.newPage();
      await page.evaluateOnNewDocument(addNotePanel);
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      await page.setViewport({ width: 1200, height: 800 });
      await page.goto(
        `${vite.origin}/?dataset=datasets/${path.basename(folder)}/good/&hide=wind&note=hello`,
      );
      await viewerDrawn(page);

      const mounted = await page.evaluate(() => ({
        before: window.notePanel.before,
        last: document.getElementById('panel').lastElementChild.id,
        text: document.getElementById('note-text').value,
        state: window.canyonViewer.state.note,
        handle: Object.keys(window.canyonViewer),
      }));
      assert.deepEqual(
        mounted.before,
        PANELS.map((panel) => panel.name),
        "mounted after the viewer's panels, their handles at hand",
      );
      assert.equal(mounted.last, 'note-box', 'its fieldset is the last of the side panel');
      assert.equal(mounted.text, 'hello', 'its key read from the address');
      assert.equal(mounted.state, 'hello');
      assert.deepEqual(
        mounted.handle,
        [
          'dataset',
          'editor',
          'editorB',
          'time',
          'navigation',
          'style',
          'volume',
          'frames',
          'probe',
          'plots',
          'figure',
          'movie',
          'section',
          'sectionMap',
          'detail',
          'state',
        ],
        'window.canyonViewer keeps its shape',
      );

      // the time slider to its end: a 'frame' event, and the address written with the note
      const track = await (await page.$('.time-slider')).boundingBox();
      await drag(page, '.time-slider .ui-slider-handle', track.width);
      await page.waitForFunction(() => window.notePanel.frames.length > 0, { timeout: 30000 });
      const frames = await page.evaluate(() => window.notePanel.frames);
      assert.deepEqual(frames.at(-1), { position: 2, playing: false });
      await page.waitForFunction(() => /[?&]t=2\b/.test(location.search), { timeout: 30000 });
      assert.match(await page.evaluate(() => location.search), /[?&]note=hello\b/);

      // a click on the view probes: a 'probe' event with the probe's result
      const centre = await page.evaluate(() => {
        const box = document.querySelector('#scene canvas').getBoundingClientRect();
        return [box.left + box.width / 2, box.top + box.height / 2];
      });
      await page.mouse.click(...centre);
      await page.waitForFunction(() => window.notePanel.probes.length > 0, { timeout: 30000 });
      const [probes, last] = await page.evaluate(() => [
        window.notePanel.probes,
        window.canyonViewer.probe.last?.kind ?? null,
      ]);
      assert.deepEqual(probes, [last], "the probe's result");

      // its own change goes into the address, after the viewer's keys, and reopens as it was
      await page.evaluate(() => {
        const input = document.getElementById('note-text');
        input.value = 'world';
        input.dispatchEvent(new Event('change'));
      });
      await page.waitForFunction(() => /[?&]note=world\b/.test(location.search), {
        timeout: 30000,
      });
      const keys = await page.evaluate(() => [...new URLSearchParams(location.search).keys()]);
      // (the click on the view kept its camera)
      assert.deepEqual(keys, ['dataset', 'variable', 't', 'camera', 'hide', 'note']);
      await page.goto(page.url());
      await viewerDrawn(page);
      assert.deepEqual(
        await page.evaluate(() => [
          document.getElementById('note-text').value,
          window.canyonViewer.state.note,
        ]),
        ['world', 'world'],
      );
      assert.deepEqual(errors, []);
      await page.close();
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
