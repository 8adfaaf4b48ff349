import test from 'node:test';
import assert from 'node:assert/strict';
import { progressBar } from '../../../tools/support/progressBar.js';

const stream = (isTTY) => ({
  isTTY,
  text: '',
  write(chunk) {
    this.text += chunk;
  },
});

test('on a terminal the bar shows frames and MB/s, and clears itself', () => {
  const terminal = stream(true);
  const bar = progressBar(terminal);
  bar.update({ phase: 'read', done: 3, total: 12, bytes: 300e6, seconds: 1.5 });
  assert.match(terminal.text, /read +\[#{8} {22}\] 3\/12 frames {2}200\.0 MB\/s/);
  bar.done();
  assert.ok(terminal.text.endsWith('\r\x1b[K'));
});

test('elsewhere, or when disabled, it prints nothing', () => {
  const pipe = stream(false);
  progressBar(pipe).update({ phase: 'read', done: 1, total: 2, bytes: 1, seconds: 1 });
  const quiet = stream(true);
  progressBar(quiet, { enabled: false }).update({
    phase: 'read',
    done: 1,
    total: 2,
    bytes: 1,
    seconds: 1,
  });
  assert.equal(pipe.text + quiet.text, '');
});
