// The seed paper's own Madrid slices (../shared/data/madrid-aqm) as a Canyon dataset, buildings
// from their mask: what the render benchmark and the golden images draw. 298–313 K over the
// codes, as the paper states, 4 m voxels.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { convertDataset } from './convertDataset.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const MADRID = path.resolve(root, '../shared/data/madrid-aqm');

/** Converts the slices into `out` (once: an existing dataset is kept); null when they are absent. */
export async function madridDataset(out) {
  if (fs.existsSync(path.join(out, 'dataset.json'))) return out;
  const slices = path.join(MADRID, 'greyscale');
  if (!fs.existsSync(slices)) return null;
  await convertDataset({
    out,
    name: 'Madrid campus (seed paper)',
    variables: [{ name: 'temperature', source: `${slices}/*.png` }],
    ranges: { temperature: [298, 313] },
    units: { temperature: 'K' },
    spacing: [4, 4, 4],
    buildings: 'mask',
  });
  return out;
}
