// Converts simulation output into a dataset folder (the contract in DESIGN.md): the converter's
// hall. One plan is made from the command line (convertPlan.js); the volume is read
// (convertRead.js: every frame parsed in worker threads and spilled as float32, giving each
// variable's grid and range), described (convertDescribe.js: the variables, among them the wind's
// speed derived from its components' spilled values, and the dataset description) and written
// (convertWrite.js: each frame coded over its variable's range into the atlas PNGs or the store);
// then come the buildings (datasetBuildings.js), the streamlines and dataset.json. Everything
// goes into a temporary folder that replaces the output folder only when all of it is written.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { WorkerPool } from '../support/workerPool.js';
import { OutputFolder } from '../io/OutputFolder.js';
import { readDatasetJson } from '../io/datasetReader.js';
import { datasetFiles, newDataset } from '../../src/shared/dataset/contract.js';
import { BUILDINGS_FILE } from '../buildings/convertBuildings.js';
import { printablePath } from '../io/printable.js';
import { checkNames, conversionPlan } from './convertPlan.js';
import { checkBeforeReading, openSources, readVolume } from './convertRead.js';
import { describeVolume } from './convertDescribe.js';
import { writeDatasetJson, writeStreamlines, writeVolume } from './convertWrite.js';
import {
  addBuildings,
  buildingsOnGrid,
  finishBuildings,
  keepBuildings,
} from './datasetBuildings.js';

const WORKER = new URL('./convertWorker.js', import.meta.url);

/**
 * @param {object} options
 * @param {string} options.out the dataset folder
 * @param {{ name: string, source: string }[]} options.variables
 * @param {Record<string, [number, number]>} [options.ranges]
 * @param {string[]} [options.wind] names of the u, v (and w) variables
 * @param {boolean} [options.derived] false: no wind_speed derived from the wind (default true)
 * @param {boolean} [options.anomaly] false: no level anomaly of θ, T and q by default (true)
 * @param {string[]} [options.anomalyNames] the scalars given a level anomaly besides
 * @param {number} [options.anomalyFrom] the frame each anomaly's `<name>_change` is taken from
 * @param {Record<string, string>} [options.units]
 * @param {number} [options.missing] the value marking missing points (besides <= -1e30 and NaN)
 * @param {number} [options.dt] seconds between frames (overrides a NetCDF time axis)
 * @param {string} [options.crs] @param {number[]} [options.origin] @param {number[]} [options.spacing]
 * @param {string} [options.name] @param {number} [options.threads]
 * @param {'png' | 'zarr'} [options.format] what the frames are written as (default: by the grid's
 *   size, zarr/convertStore.js)
 * @param {(event: object) => void} [hooks.progress] @param {(line: string) => void} [hooks.log]
 *   @param {(line: string) => void} [hooks.warn]
 * @returns {Promise<object>} the dataset.json written
 */
export async function convertDataset(options, hooks = {}) {
  const log = hooks.log ?? (() => {});
  const plan = conversionPlan(options);
  const previous = existingDataset(plan.out);
  const output = new OutputFolder(plan.out, { inputs: plan.inputPaths, warn: hooks.warn ?? log });
  try {
    // --mask-buildings: the buildings are made on the volume's grid before its ranges, and the
    // cells inside them become missing in every frame
    let masked = null;
    const maskCells = plan.maskBuildings
      ? async (grid) => {
          masked = await buildingsOnGrid(grid, plan, output, hooks);
          return masked.summary.hidden;
        }
      : null;
    let dataset;
    if (plan.inputs.length > 0) {
      dataset = await convertVolume(plan, output, { ...hooks, maskCells });
      if (masked) dataset.buildings = BUILDINGS_FILE;
      if (!plan.buildings) keepBuildings(previous, dataset, plan, output, log);
    } else if (previous) dataset = keepDataset(previous, plan, output);
    else dataset = newDataset(plan.name);
    // (buildings made with the volume for --mask-buildings are in place already)
    if (plan.buildings && masked) finishBuildings(dataset, output, masked);
    else if (plan.buildings) await addBuildings(dataset, plan, output, hooks);
    if (plan.streamlines) writeStreamlines(dataset, output, plan.streamlines, log);
    writeDatasetJson(dataset, output);
    output.commit();
    return dataset;
  } catch (error) {
    output.discard();
    throw writeError(error, plan.out);
  }
}

/** The volume part: read, described and written into `output`; its dataset description. */
async function convertVolume(plan, output, hooks) {
  const log = hooks.log ?? (() => {});
  checkNames(plan);
  const sources = await openSources(plan);
  checkBeforeReading(sources, plan, output);
  let pool = null;
  try {
    pool = new WorkerPool(
      WORKER,
      Math.min(
        plan.threads ?? Infinity,
        sources[0].frames.length * sources.length,
        defaultThreads(),
      ),
      // (the workers' warnings, non-finite values counted, clear the progress bar as others do)
      { warn: hooks.warn ?? log },
    );
    const rawFolder = output.path('.raw');
    fs.mkdirSync(rawFolder, { recursive: true });
    const progress = hooks.progress ?? (() => {});
    const job = {
      pool,
      rawFile: (name, t) => path.join(rawFolder, `${name}.${t}.f32`),
      progress,
      meter: progressMeter(progress),
      log,
      warn: hooks.warn ?? log,
      maskCells: hooks.maskCells,
    };
    const volume = await readVolume(sources, plan, job);
    const described = await describeVolume(plan, volume, job);
    await writeVolume(described, volume, output, job);
    fs.rmSync(rawFolder, { recursive: true, force: true });
    return described.dataset;
  } finally {
    await pool?.close();
  }
}

/**
 * The progress of one volume's phases: `report(phase)` gives a (done, total) reporter whose
 * events carry the bytes read so far (`bytes`, which reading adds to) and the seconds since.
 */
function progressMeter(progress) {
  const started = performance.now();
  const meter = {
    bytes: 0,
    report: (phase) => (done, total) =>
      progress({
        phase,
        done,
        total,
        bytes: meter.bytes,
        seconds: (performance.now() - started) / 1000,
      }),
  };
  return meter;
}

function defaultThreads() {
  return Math.max(1, Number(process.env.CANYON_THREADS) || os.availableParallelism());
}

/** The dataset.json already in a folder, or null. */
function existingDataset(folder) {
  try {
    return readDatasetJson(folder);
  } catch {
    return null;
  }
}

/** No volume given: the dataset in --out, its files copied across (renamed by --name). */
function keepDataset(previous, plan, output) {
  // only Canyon's files: the user's own move across when the folder is committed
  for (const file of datasetFiles(previous)) {
    // (the store has no file for a brick that is all missing)
    if (previous.store && !fs.existsSync(path.join(plan.out, file))) continue;
    fs.mkdirSync(path.dirname(output.path(file)), { recursive: true });
    fs.copyFileSync(path.join(plan.out, file), output.path(file));
  }
  if (plan.nameGiven) previous.name = plan.name;
  return previous;
}

/** A full disk or a folder that cannot be written, said plainly; other errors as they are. */
function writeError(error, out) {
  if (error.name === 'DatasetError')
    return new InputError(
      `the converted dataset would not be valid: ${error.message}; check the input`,
    );
  const code = /\b(ENOSPC|EDQUOT|EACCES|EPERM|EROFS)\b/.exec(`${error.code} ${error.message}`)?.[1];
  if (!code || error.name === 'InputError') return error;
  const why =
    {
      ENOSPC: 'the disk is full',
      EDQUOT: 'the disk quota is used up',
      EROFS: 'the file system is read-only',
    }[code] ?? 'permission denied';
  return new InputError(
    `--out ${printablePath(out)}: cannot write the dataset (${why}: ${error.message}); nothing ` +
      `was changed in ${printablePath(out)}. Free space or choose another --out`,
  );
}
