// The converter's Zarr part: which format a conversion writes, and the store written from the
// spilled float32 frames, one worker task per frame of each variable (pyramidWriter.js), after
// the metadata (storeLayout.js). The frames are read back a run of bricks at a time, so memory
// stays bounded whatever the grid; the tasks run in parallel on the converter's worker pool.
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { atlasLayout } from '../../src/shared/atlasLayout.js';
import { BRICK, GZIP_LEVEL, storeKeys, storeNameClash, writeStoreMetadata } from './storeLayout.js';

/** Voxels per frame above which the default format is zarr: 512³ (a 512 MB float32 frame). */
export const ZARR_DEFAULT_VOXELS = 512 ** 3;

export const FORMATS = ['png', 'zarr'];

/**
 * What a conversion writes: { png: the atlas layout or null, zarr: whether it writes the store }.
 * --format png writes the atlas PNGs alone (refused for a grid whose atlas a GPU cannot hold);
 * --format zarr the store and, while the atlas fits, the PNGs too (streamlines, a second
 * variable and --buildings mask read them). The default is png, or zarr above ZARR_DEFAULT_VOXELS or when the atlas is too
 * large.
 */
export function outputFormats(dimensions, format) {
  let layout = null;
  let tooLarge = null;
  try {
    layout = atlasLayout(dimensions);
  } catch (error) {
    if (!(error instanceof RangeError)) throw error;
    tooLarge = error;
  }
  const voxels = dimensions[0] * dimensions[1] * dimensions[2];
  const chosen = format ?? (layout && voxels <= ZARR_DEFAULT_VOXELS ? 'png' : 'zarr');
  if (chosen === 'png' && !layout)
    throw new InputError(
      `--format png: ${tooLarge.message}; or give --format zarr, which bricks any grid`,
    );
  return { png: layout, zarr: chosen === 'zarr' };
}

/** Refuses variable names the store's layout cannot hold. */
export function checkStoreNames(names) {
  for (const name of names) {
    const clash = storeNameClash(name, names);
    if (clash)
      throw new InputError(
        `--var ${name}: with --format zarr, ${clash}; name the variable otherwise`,
      );
  }
}

/**
 * Adds the store to `dataset` (its `store` key and each variable's `arrays` and `minmax`) and
 * writes it into `folder`: metadata first, then every frame of every encoding on the pool.
 * @param {object} context
 * @param {import('../support/workerPool.js').WorkerPool} context.pool
 * @param {{ name: string, kind: string, range: number[], components: string[] }[]} context.encodings
 * @param {(name: string, t: number) => string} context.rawFile
 * @param {(done: number, total: number) => void} context.report
 */
export async function writeStore(folder, dataset, { pool, encodings, rawFile, report }) {
  const names = Object.keys(dataset.variables);
  const keys = storeKeys(dataset.grid.dimensions, names);
  dataset.store = keys.store;
  for (const name of names) Object.assign(dataset.variables[name], keys.variables[name]);
  writeStoreMetadata(folder, dataset);
  const frameCount = dataset.times.length;
  const total = frameCount * encodings.length;
  let done = 0;
  report(0, total);
  const results = await Promise.all(
    encodings.map((encoding) =>
      Promise.all(
        Array.from({ length: frameCount }, async (_, t) => {
          const { arrays, minmax } = dataset.variables[encoding.name];
          const result = await pool.run({
            type: 'zarr',
            kind: encoding.kind,
            range: encoding.range,
            t,
            dimensions: dataset.grid.dimensions,
            brick: BRICK,
            gzip: GZIP_LEVEL,
            rawFiles: encoding.components.map((name) => rawFile(name, t)),
            arrays: arrays.map((array) => path.join(folder, array)),
            minmax: minmax.map((array) => path.join(folder, array)),
          });
          report(++done, total);
          return result;
        }),
      ),
    ),
  );
  const all = results.flat();
  return {
    bricks: all.reduce((sum, r) => sum + r.bricks, 0),
    bytes: all.reduce((sum, r) => sum + r.bytes, 0),
    // per encoding, per frame: the values clamped to the range, as the PNG encoder counts them
    results,
  };
}
