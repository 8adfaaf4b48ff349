// The values store (src/shared/dataset/README.md, "values"): every scalar variable's exact
// float32 values beside its 8-bit codes, so that the page's readouts (the probe, the plots, their
// CSV) give the file's numbers, not one of 254 steps over the range. A Zarr v3 store of one
// array per scalar,
//
//   values.zarr/zarr.json          group, its arrays' metadata consolidated (xarray opens it)
//   values.zarr/<variable>         float32 (t, z, y, x), NaN missing, gzip chunks of one frame's
//                                  whole columns (1, nz, 32, 32): one chunk is a profile, a time
//                                  series is one chunk a frame
//
// written from the spilled float32 frames, one worker task a frame of each scalar
// (valuesWriter.js), after the metadata. Vectors have none (their components are not variables).
import path from 'node:path';
import { arrayMetadata, groupMetadata, writeZarrJson } from './zarrJson.js';
import { GZIP_LEVEL } from './storeLayout.js';
import { VALUES_FORMAT } from '../../src/shared/dataset/contract.js';
import { layerCentre } from '../../src/shared/levels.js';

export const VALUES_FOLDER = 'values.zarr';
/** A chunk's edge along y and x: 32 × 32 columns, a profile and its neighbours in one read. */
export const VALUES_CHUNK = 32;

/** The `values` key of dataset.json and each scalar's `values` path. */
export function valuesKeys(grid, names) {
  return {
    values: {
      path: VALUES_FOLDER,
      format: VALUES_FORMAT,
      chunk: [grid.dimensions[2], VALUES_CHUNK, VALUES_CHUNK],
    },
    variables: Object.fromEntries(names.map((name) => [name, `${VALUES_FOLDER}/${name}`])),
  };
}

/**
 * Adds the values store to `dataset` (its `values` key and each scalar's `values`) and writes it
 * into `folder`: metadata first, then every frame of every scalar on the pool.
 * @param {object} context
 * @param {import('../support/workerPool.js').WorkerPool} context.pool
 * @param {(name: string, t: number) => string} context.rawFile each spilled frame
 * @param {(done: number, total: number) => void} context.report
 * @returns {Promise<{ chunks: number, bytes: number }>}
 */
export async function writeValues(folder, dataset, { pool, rawFile, report }) {
  const names = Object.keys(dataset.variables).filter(
    (name) => dataset.variables[name].kind === 'scalar',
  );
  const keys = valuesKeys(dataset.grid, names);
  dataset.values = keys.values;
  for (const name of names) dataset.variables[name].values = keys.variables[name];
  writeValuesMetadata(folder, dataset, names);
  const frames = dataset.times.length;
  let done = 0;
  report(0, frames * names.length);
  const results = await Promise.all(
    names.flatMap((name) =>
      Array.from({ length: frames }, async (_, t) => {
        const result = await pool.run({
          type: 'values',
          rawFile: rawFile(name, t),
          dimensions: dataset.grid.dimensions,
          chunk: dataset.values.chunk,
          t,
          array: path.join(folder, dataset.variables[name].values),
          gzip: GZIP_LEVEL,
        });
        report(++done, frames * names.length);
        return result;
      }),
    ),
  );
  return {
    chunks: results.reduce((sum, r) => sum + r.chunks, 0),
    bytes: results.reduce((sum, r) => sum + r.bytes, 0),
  };
}

/** Every zarr.json of the values store, the group's last with its arrays' metadata inline. */
function writeValuesMetadata(folder, dataset, names) {
  const { grid, times, values, variables } = dataset;
  const [nx, ny, nz] = grid.dimensions;
  const nodes = {};
  for (const name of names) {
    const variable = variables[name];
    const metadata = arrayMetadata({
      shape: [times.length, nz, ny, nx],
      chunks: [1, ...values.chunk],
      dimensions: ['t', 'z', 'y', 'x'],
      dataType: 'float32',
      gzip: GZIP_LEVEL,
      fill: 'NaN',
      attributes: {
        ...(variable.units ? { units: variable.units } : {}),
        long_name: variable.longName ?? name,
        // where each layer's values are: what a reader without dataset.json needs to place them
        'canyon:heights': Array.from({ length: nz }, (_, k) => layerCentre(grid, k)),
        'canyon:times': times,
      },
    });
    nodes[name] = metadata;
    writeZarrJson(path.join(folder, variable.values), metadata);
  }
  writeZarrJson(path.join(folder, values.path), {
    ...groupMetadata({
      canyon: {
        format: 'canyon-values',
        version: 1,
        grid: { dimensions: grid.dimensions, spacing: grid.spacing, origin: grid.origin },
      },
    }),
    consolidated_metadata: { kind: 'inline', must_understand: false, metadata: nodes },
  });
}
