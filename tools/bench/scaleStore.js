// Writes a scale benchmark dataset (tools/bench/scaleBench.js) as the converter writes one with
// --format zarr: the Zarr store (metadata by storeLayout.js, each frame by the converter's
// pyramid writer from the procedural field of scaleField.js) and, while the grid's atlas fits,
// the PNG atlas frames too; then dataset.json, validated by the contract. Without an atlas the
// variable's frames are in the store alone (no `frames` key). Frames are written on a pool of
// worker threads (scaleWorker.js), or in this thread with threads: 0 (the tests).
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { WorkerPool } from '../support/workerPool.js';
import { outputFormats } from '../store/convertStore.js';
import { BRICK, GZIP_LEVEL, storeKeys, writeStoreMetadata } from '../store/storeLayout.js';
import { DATASET_FILE, datasetJsonText, newDataset } from '../../src/shared/dataset/contract.js';
import { FRAME_SECONDS, SCALE_RANGE, scaleGrid } from './scaleField.js';
import { SCALE_TASKS } from './scaleTasks.js';

const VARIABLE = 'temperature';

/** dataset.json of a scale dataset before its frames are written (the store's keys included). */
export function scaleDataset(dimensions, frames, { png = true } = {}) {
  const layout = png ? outputFormats(dimensions, 'zarr').png : null;
  const dataset = newDataset(`scale-${dimensions.join('x')}`, {
    grid: scaleGrid(dimensions),
    atlas: layout,
    times: Array.from({ length: frames }, (_, t) => t * FRAME_SECONDS),
    variables: {
      [VARIABLE]: {
        kind: 'scalar',
        units: 'K',
        longName: 'air temperature (procedural: a warm street canyon and a moving plume)',
        range: [...SCALE_RANGE],
        encoding: 'uint8',
        missing: 0,
        ...(layout
          ? {
              frames: Array.from(
                { length: frames },
                (_, t) => `${VARIABLE}/${String(t).padStart(3, '0')}.png`,
              ),
            }
          : {}),
      },
    },
    sources: { [VARIABLE]: 'procedural (tools/bench/scaleField.js)' },
  });
  const keys = storeKeys(dimensions, [VARIABLE]);
  dataset.store = keys.store;
  Object.assign(dataset.variables[VARIABLE], keys.variables[VARIABLE]);
  return dataset;
}

/** Runs tasks on a pool of `threads` workers, or one after the other here with 0. */
async function runTasks(tasks, threads) {
  if (threads === 0) {
    const results = [];
    for (const task of tasks) results.push(await SCALE_TASKS[task.type](task));
    return results;
  }
  const pool = new WorkerPool(new URL('./scaleWorker.js', import.meta.url), threads);
  try {
    return await Promise.all(tasks.map((task) => pool.run(task)));
  } finally {
    await pool.close();
  }
}

/** The store's frames: each one task of the pyramid writer. */
async function writeStoreFrames(folder, dataset, threads) {
  const { arrays, minmax } = dataset.variables[VARIABLE];
  const tasks = dataset.times.map((_, t) => ({
    type: 'zarr',
    dimensions: dataset.grid.dimensions,
    t,
    brick: BRICK,
    gzip: GZIP_LEVEL,
    arrays: arrays.map((array) => path.join(folder, array)),
    minmax: minmax.map((array) => path.join(folder, array)),
  }));
  return runTasks(tasks, threads);
}

/** The atlas PNG frames, each by way of a raw frame in `folder`/raw deleted after. */
async function writePngFrames(folder, dataset, threads) {
  const variable = dataset.variables[VARIABLE];
  fs.mkdirSync(path.join(folder, VARIABLE), { recursive: true });
  const raw = fs.mkdtempSync(path.join(folder, 'raw-'));
  const tasks = variable.frames.map((frame, t) => ({
    type: 'png',
    dimensions: dataset.grid.dimensions,
    t,
    layout: dataset.atlas,
    pngFile: path.join(folder, frame),
    rawFile: path.join(raw, `${t}.f32`),
    variable: {
      name: VARIABLE,
      kind: 'scalar',
      units: variable.units,
      range: variable.range,
      spacing: dataset.grid.spacing,
    },
  }));
  try {
    return await runTasks(tasks, threads);
  } finally {
    fs.rmSync(raw, { recursive: true, force: true });
  }
}

/**
 * Writes the dataset of `dimensions` with `frames` frames into `folder` (emptied first). `png`:
 * write the atlas PNGs where the atlas fits (default); onStoreWritten() is called between the
 * store and the PNGs (the bench reads the peak RSS of the store there). Returns the dataset and what it took:
 * { dataset, store: { seconds, bricks, bytes }, png: { seconds, bytes } | null }.
 */
export async function writeScaleDataset(
  folder,
  { dimensions, frames, threads, png = true, onStoreWritten = () => {} },
) {
  const workers = threads ?? Math.min(frames, os.availableParallelism());
  fs.rmSync(folder, { recursive: true, force: true });
  fs.mkdirSync(folder, { recursive: true });
  const dataset = scaleDataset(dimensions, frames, { png });
  writeStoreMetadata(folder, dataset);
  let started = performance.now();
  const frameResults = await writeStoreFrames(folder, dataset, workers);
  const store = {
    seconds: (performance.now() - started) / 1000,
    bricks: frameResults.reduce((sum, r) => sum + r.bricks, 0),
    bytes: frameResults.reduce((sum, r) => sum + r.bytes, 0),
  };
  onStoreWritten();
  let pngs = null;
  if (dataset.atlas) {
    started = performance.now();
    const results = await writePngFrames(folder, dataset, workers);
    pngs = {
      seconds: (performance.now() - started) / 1000,
      bytes: results.reduce((sum, r) => sum + r.bytes, 0),
    };
  }
  dataset.variables[VARIABLE].clamped = {
    below: frameResults.reduce((sum, r) => sum + r.below, 0),
    above: frameResults.reduce((sum, r) => sum + r.above, 0),
  };
  fs.writeFileSync(path.join(folder, DATASET_FILE), datasetJsonText(dataset));
  return { dataset, store, png: pngs };
}

/**
 * The same dataset with its frames in the store alone (no atlas, no `frames`): what the viewer
 * reads through the store even where PNG frames exist. Written as `folder`/dataset.json; the
 * store itself stays where it is (the bench serves it under this folder's URL).
 */
export function writeStoreOnlyView(folder, dataset) {
  const view = structuredClone(dataset);
  delete view.atlas;
  delete view.variables[VARIABLE].frames;
  fs.mkdirSync(folder, { recursive: true });
  fs.writeFileSync(path.join(folder, DATASET_FILE), datasetJsonText(view));
  return view;
}
