// The converter's building sources (`--buildings`), one module each, listed here once, in the
// order they are tried. A source module exports
//   name                      its name ('mask', 'palm-static', 'stl', …)
//   describes                 what to give it, in a few words, for the message on a file no
//                             source takes ("an STL file (ASCII or binary)")
//   detect(file, head)        whether it takes `--buildings FILE`: by the word (mask), the first
//                             bytes (head: up to 512 of them, null when the file cannot be read),
//                             the contents or the name; may return a promise
//   open(file, options)       the source, given the converter's options (heightField,
//                             heightUnit, storeyHeight, crs) and datasetFolder (the dataset's
//                             folder, or null): { format, choice, crs, extent, skipped,
//                             buildings() } (an async generator of buildings: { id, height,
//                             footprint: { polygons, base } } or { id, surfaces, oriented }) and,
//                             where it has them, gridFrame (its geometry is in the grid's frame),
//                             gridOffset(grid) and markHidden(cells, grid) (convertBuildings.js)
// Adding a source is a module and a line below.
import fs from 'node:fs';
import { InputError } from '../support/InputError.js';
import * as mask from './maskSource.js';
import * as palmStatic from './palmStaticSource.js';
import * as stl from './stlSource.js';
import * as shapefile from './shapefileSource.js';
import * as cityGml from './cityGmlSource.js';
import * as cityJson from './cityJsonSource.js';

export const SOURCES = [mask, palmStatic, stl, shapefile, cityGml, cityJson];

const HEAD_BYTES = 512;

/** The first bytes of a file, or null when it cannot be read (no such file, a folder, "mask"). */
function readHead(file) {
  let fd;
  try {
    fd = fs.openSync(file, 'r');
    const head = Buffer.alloc(HEAD_BYTES);
    return head.subarray(0, fs.readSync(fd, head, 0, HEAD_BYTES, 0));
  } catch {
    return null;
  } finally {
    if (fd !== undefined) fs.closeSync(fd);
  }
}

/** The first source that takes `file`, or null. */
export async function detectBuildingSource(file) {
  const head = readHead(file);
  for (const source of SOURCES) if (await source.detect(file, head)) return source;
  return null;
}

/** Opens the source `--buildings` names (see above). */
export async function openBuildingSource(file, options, datasetFolder) {
  const source = await detectBuildingSource(file);
  if (!source) {
    const sources = new Intl.ListFormat('en', { type: 'disjunction' });
    throw new InputError(
      `--buildings ${file}: unknown format; give ${sources.format(SOURCES.map((each) => each.describes))}`,
    );
  }
  return source.open(file, { ...options, datasetFolder: datasetFolder ?? null });
}
