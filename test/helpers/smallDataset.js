// A small real dataset, converted from EULAG dumps as a user would (8×6×3 cells, `frames` frames
// of temperature), and variants of it with dataset.json edited or files added or removed, for
// the browser tests of bad and hostile data.
import fs from 'node:fs';
import path from 'node:path';
import { convertOk } from './runTool.js';
import { writeEulagDump } from '../../tools/fixtures/eulagWriter.js';

/**
 * Converts the dataset into `folder`/good and returns `variant(name, edit, files)`, which copies
 * it to `folder`/name, lets `edit(dataset)` change dataset.json and writes `files` (relative path
 * to text, or null to remove the file).
 */
export function smallDatasetVariants(folder, frames = 1) {
  const grid = { dimensions: [8, 6, 3], spacing: [4, 4, 4] };
  const values = new Float32Array(8 * 6 * 3).map((_, n) => 300 + (n % 11) * 0.5);
  for (let t = 0; t < frames; t++)
    writeEulagDump(
      path.join(folder, `T_${t}.txt`),
      values.map((v) => v + t),
      grid,
    );
  const good = path.join(folder, 'good');
  convertOk(good, '--var', `temperature=${folder}/T_*.txt`);
  return (name, edit, files = {}) => {
    const out = path.join(folder, name);
    fs.cpSync(good, out, { recursive: true });
    const dataset = JSON.parse(fs.readFileSync(path.join(out, 'dataset.json'), 'utf8'));
    edit(dataset);
    fs.writeFileSync(path.join(out, 'dataset.json'), JSON.stringify(dataset));
    for (const [file, text] of Object.entries(files)) {
      if (text === null) fs.rmSync(path.join(out, file));
      else fs.writeFileSync(path.join(out, file), text);
    }
  };
}
