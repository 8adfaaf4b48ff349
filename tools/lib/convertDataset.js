// Converts simulation output into a dataset folder (the contract in DESIGN.md). Two passes over
// the frames, both in worker threads: "read" parses every frame and spills it as float32, giving
// each variable's grid and range; "encode" codes each frame over its variable's range and writes
// the atlas PNGs. Between them, the wind's speed is derived from its components' spilled values
// (derivedSpeed.js) and spilled as one more scalar. Everything goes into a temporary folder that
// replaces the output folder only when all of it is written.
import fs from 'node:fs';
import { readPng } from './pngFile.js';
import { vectorFieldFromAtlas } from '../../src/shared/flow/vectorField.js';
import { layerToHeight } from '../../src/shared/levels.js';
import { computeStreamlines } from '../../src/shared/flow/streamlines.js';
import { lineSetX3d } from '../../src/shared/flow/streamlineGeometry.js';
import os from 'node:os';
import path from 'node:path';
import { InputError } from './InputError.js';
import { WorkerPool } from './workerPool.js';
import { resolveSource } from './sources.js';
import { frameLabel } from '../formats/index.js';
import { checkStoreNames, outputFormats, writeStore } from './zarr/convertStore.js';
import { OutputFolder } from './OutputFolder.js';
import { readDatasetJson, readFrameCodes } from './datasetReader.js';
import {
  DATASET_FILE,
  datasetFiles,
  datasetJsonText,
  newDataset,
} from '../../src/shared/dataset/contract.js';
import { BUILDINGS_FILE, convertBuildings } from '../buildings/convertBuildings.js';
import { SPEED_QUANTITY, speedName } from './derivedSpeed.js';
import { checkDeclaredGrid, checkFreeSpace } from './conversionLimits.js';
import { printablePath } from './printable.js';

const STREAMLINES_FOLDER = 'streamlines';

const WORKER = new URL('./convertWorker.js', import.meta.url);

/**
 * @param {object} options
 * @param {string} options.out the dataset folder
 * @param {{ name: string, source: string }[]} options.variables
 * @param {Record<string, [number, number]>} [options.ranges]
 * @param {string[]} [options.wind] names of the u, v (and w) variables
 * @param {boolean} [options.derived] false: no wind_speed derived from the wind (default true)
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
  if (options.variables.length === 0 && !options.buildings && !options.streamlines) {
    throw new InputError(
      'nothing to convert: give at least one --var NAME=SOURCE, --buildings FILE or --streamlines',
    );
  }
  const previous = existingDataset(options.out);
  const output = new OutputFolder(options.out, {
    inputs: inputPaths(options),
    warn: hooks.warn ?? log,
  });
  try {
    let dataset;
    // --mask-buildings: the buildings are made on the volume's grid before its ranges, and the
    // cells inside them become missing in every frame
    let masked = null;
    const maskCells = options.maskBuildings
      ? async (grid) => {
          masked = await buildingsOnGrid(grid, options, output, hooks);
          return masked.summary.hidden;
        }
      : null;
    if (options.variables.length > 0) {
      dataset = await convertVolume(options, output, { ...hooks, maskCells });
      if (masked) dataset.buildings = BUILDINGS_FILE;
      if (!options.buildings && previous?.buildings && sameGrid(previous.grid, dataset.grid)) {
        // re-converting a volume on the same grid keeps the buildings that were there
        fs.copyFileSync(
          path.join(options.out, previous.buildings),
          output.path(previous.buildings),
        );
        dataset.buildings = previous.buildings;
        if (previous.buildingsExtent) dataset.buildingsExtent = previous.buildingsExtent;
        // (not buildingsCoverMissing: the new volume's missing voxels may lie elsewhere)
        log(`buildings: kept ${previous.buildings} of the existing dataset (same grid)`);
      }
    } else if (previous) {
      // only Canyon's files: the user's own move across when the folder is committed
      for (const file of datasetFiles(previous)) {
        // (the store has no file for a brick that is all missing)
        if (previous.store && !fs.existsSync(path.join(options.out, file))) continue;
        fs.mkdirSync(path.dirname(output.path(file)), { recursive: true });
        fs.copyFileSync(path.join(options.out, file), output.path(file));
      }
      dataset = previous;
      if (options.name) dataset.name = options.name;
    } else {
      dataset = newDataset(options.name ?? path.basename(path.resolve(options.out)));
    }
    // (buildings made with the volume for --mask-buildings are in place already)
    if (options.buildings && masked) finishBuildings(dataset, output, masked);
    else if (options.buildings) await addBuildings(dataset, options, output, hooks);
    if (options.streamlines) writeStreamlines(dataset, output, options.streamlines, log);
    fs.writeFileSync(output.path(DATASET_FILE), datasetJsonText(dataset));
    output.commit();
    return dataset;
  } catch (error) {
    output.discard();
    throw writeError(error, options.out);
  }
}

/**
 * The paths a conversion reads (the fixed part of each glob, each NetCDF file, the buildings
 * file), which the output folder must not hold.
 */
function inputPaths(options) {
  const paths = options.variables.map(({ source }) => {
    const fixed = source.split(/[*?[{]/)[0];
    return fixed === source ? source.replace(/:[^:/\\]*$/, '') : path.dirname(`${fixed}x`);
  });
  if (options.buildings && options.buildings !== 'mask') paths.push(options.buildings);
  return paths;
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

/** Converts --buildings into the folder, on the dataset's grid (the mask reads its volume there). */
async function buildingsOnGrid(grid, options, output, hooks) {
  return convertBuildings(
    options,
    {
      grid: grid?.dimensions ? grid : null,
      datasetFolder: options.buildings === 'mask' ? output.path() : null,
      outputFile: output.path(BUILDINGS_FILE),
    },
    hooks,
  );
}

async function addBuildings(dataset, options, output, hooks) {
  if (options.buildings === 'mask' && dataset.grid?.dimensions && !dataset.atlas)
    throw new InputError(
      `--buildings mask: the blocks are made from the volume's PNG frames, and this grid (${dataset.grid.dimensions.join('×')}) is too large for them; give the buildings from a file`,
    );
  fs.writeFileSync(output.path(DATASET_FILE), datasetJsonText(dataset));
  const result = await buildingsOnGrid(dataset.grid, options, output, hooks);
  if (!dataset.grid) dataset.grid = result.grid;
  finishBuildings(dataset, output, result);
}

/** The buildings' keys in dataset.json, once buildings.x3d is written. */
function finishBuildings(dataset, output, { summary }) {
  dataset.buildings = BUILDINGS_FILE;
  // where the buildings are, in the grid frame, for framing the camera
  dataset.buildingsExtent = summary.extent;
  // buildings that hide every missing voxel (blocks made from the mask, or footprints whose
  // cells hold all of them): pages showing them may let the ray caster skip its per-sample
  // mask (VolumeData missing="occluded")
  if (hidesMissing(output.path(), dataset, summary.hidden)) dataset.buildingsCoverMissing = true;
  else delete dataset.buildingsCoverMissing;
}

/**
 * Marks the cells inside the buildings missing in every spilled frame (immersed-boundary models
 * store numbers there), and corrects each frame's range and count of missing values.
 */
function maskRawFrames(sources, summaries, hidden, rawFile, log) {
  let cells = 0;
  for (let n = 0; n < hidden.length; n++) cells += hidden[n];
  if (cells === 0)
    throw new InputError(
      '--mask-buildings: no cell of the grid lies inside the buildings; check their frame',
    );
  // a band of values at a time, read and written back in place: never a whole frame
  const band = new Float32Array(Math.min(hidden.length, 2 ** 20));
  const bytes = new Uint8Array(band.buffer);
  sources.forEach((source, s) =>
    summaries[s].forEach((summary, t) => {
      const fd = fs.openSync(rawFile(source.name, t), 'r+');
      let min = Infinity;
      let max = -Infinity;
      let missing = 0;
      try {
        const count = fs.fstatSync(fd).size / 4;
        for (let first = 0; first < count; first += band.length) {
          const length = Math.min(band.length, count - first);
          const size = 4 * length;
          for (let done = 0, got = 1; done < size && got > 0; done += got)
            got = fs.readSync(fd, bytes, done, size - done, 4 * first + done);
          for (let n = 0; n < length; n++) {
            if (hidden[first + n]) band[n] = NaN;
            const value = band[n];
            if (value !== value) missing++;
            else {
              if (value < min) min = value;
              if (value > max) max = value;
            }
          }
          for (let done = 0; done < size;)
            done += fs.writeSync(fd, bytes, done, size - done, 4 * first + done);
        }
      } finally {
        fs.closeSync(fd);
      }
      Object.assign(summary, { min, max, missing });
    }),
  );
  log(`--mask-buildings: ${cells} cells inside the buildings are missing in every frame`);
}

/**
 * One X3D line set per frame of the dataset's wind (streamlines/NNN.x3d, in the grid frame:
 * metres east, north, up from the origin, as buildings.x3d), listed in dataset.json. The lines
 * come from the decoded atlas, as the page decodes it, so both draw the same lines.
 */
function writeStreamlines(dataset, output, given, log) {
  const name = Object.keys(dataset.variables ?? {}).find(
    (variable) => dataset.variables[variable].kind === 'vector',
  );
  if (!name)
    throw new InputError(
      '--streamlines: the dataset has no wind vector; give its components with --wind U,V[,W]',
    );
  const wind = dataset.variables[name];
  if (!wind.frames)
    throw new InputError(
      `--streamlines: the grid (${dataset.grid.dimensions.join('×')}) is too large for the atlas PNGs they are traced in; crop or subsample it`,
    );
  const { spacing, dimensions } = dataset.grid;
  fs.mkdirSync(output.path(STREAMLINES_FOLDER), { recursive: true });
  let range = given.speedRange ?? null;
  dataset.streamlines = wind.frames.map((frame, t) => {
    const image = readPng(output.path(frame));
    const levels = Array.isArray(dataset.grid.levels) ? dataset.grid.levels : null;
    const field = vectorFieldFromAtlas(
      image.rgba,
      dataset.atlas,
      wind.range,
      spacing,
      dimensions,
      levels,
    );
    let result;
    try {
      result = computeStreamlines(field, { ...given, speedRange: range ?? undefined }, frame);
    } catch (error) {
      throw new InputError(`--streamlines: ${error.message}`);
    }
    // one colour scale for every frame: the first frame's
    range ??= result.range;
    const file = `${STREAMLINES_FOLDER}/${String(t).padStart(3, '0')}.x3d`;
    const toFrame = ([x, y, z]) => [
      x * spacing[0],
      y * spacing[1],
      levels ? layerToHeight(levels, z) : z * spacing[2],
    ];
    fs.writeFileSync(
      output.path(file),
      lineSetX3d(result.lines, toFrame, range, {
        frame: 'metres east, north, up from the grid origin',
        variable: name,
        units: wind.units ?? '',
        time: dataset.times?.[t] ?? t,
      }),
    );
    log(
      `streamlines: ${file}: ${result.lines.length} lines from ${result.seeds} seeds in ${result.seconds.toFixed(2)} s`,
    );
    return file;
  });
  dataset.streamlineSpeedRange = range;
}

/** The dataset.json already in a folder, or null. */
function existingDataset(folder) {
  try {
    return readDatasetJson(folder);
  } catch {
    return null;
  }
}

function sameGrid(a, b) {
  return (
    JSON.stringify([a?.dimensions, a?.spacing, a?.origin, a?.crs]) ===
    JSON.stringify([b?.dimensions, b?.spacing, b?.origin, b?.crs])
  );
}

/** The volume part: both passes into `output`; returns the dataset description (not yet written). */
async function convertVolume(options, output, hooks) {
  const log = hooks.log ?? (() => {});
  const warn = hooks.warn ?? log;
  const progress = hooks.progress ?? (() => {});
  const ranges = options.ranges ?? {};
  const units = options.units ?? {};
  const wind = options.wind ?? [];
  checkNames(options.variables, wind, ranges, units, options.derived !== false);

  const sources = [];
  for (const { name, source } of options.variables) {
    sources.push(
      await resolveSource(name, source, { missing: options.missing, axes: options.axes }),
    );
  }
  const frameCount = sources[0].frames.length;
  for (const source of sources) {
    if (source.frames.length !== frameCount) {
      throw new InputError(
        `--var ${source.name}: has ${source.frames.length} time step(s) but ${sources[0].name} has ` +
          `${frameCount}; every variable needs the same frames`,
      );
    }
  }
  checkBeforeReading(sources, frameCount, options, output);

  let pool = null;
  try {
    pool = new WorkerPool(
      WORKER,
      Math.min(options.threads ?? Infinity, frameCount * sources.length, defaultThreads()),
      // (the workers' warnings, non-finite values counted, clear the progress bar as others do)
      { warn },
    );
    const rawFolder = output.path('.raw');
    fs.mkdirSync(rawFolder, { recursive: true });
    const rawFile = (name, t) => path.join(rawFolder, `${name}.${t}.f32`);

    // pass 1: read every frame
    const totalReads = frameCount * sources.length;
    let reads = 0;
    let bytesRead = 0;
    const started = performance.now();
    progress({ phase: 'read', done: 0, total: totalReads, bytes: 0, seconds: 0 });
    const summaries = await Promise.all(
      sources.map((source) =>
        Promise.all(
          source.frames.map(async (frame, t) => {
            const summary = await pool.run({
              type: 'read',
              frame,
              options: {
                missing: options.missing,
                name: source.name,
                greyRange: ranges[source.name],
              },
              rawFile: rawFile(source.name, t),
            });
            reads++;
            bytesRead += summary.bytes;
            progress({
              phase: 'read',
              done: reads,
              total: totalReads,
              bytes: bytesRead,
              seconds: (performance.now() - started) / 1000,
            });
            return summary;
          }),
        ),
      ),
    );
    const grid = reconcileGrids(sources, summaries, options, log);
    if (hooks.maskCells)
      maskRawFrames(sources, summaries, await hooks.maskCells(grid), rawFile, log);
    // the atlas PNGs (null: the grid is too large for one) and/or the Zarr store
    const formats = outputFormats(grid.dimensions, options.format);
    const layout = formats.png;

    // ranges: given, or min/max over all frames ignoring missing values
    const variables = {};
    const encodings = [];
    const scalars = sources.filter((source) => !wind.includes(source.name));
    for (const source of scalars) {
      const index = sources.indexOf(source);
      const range = ranges[source.name] ?? dataRange(summaries[index], source.name);
      if (!ranges[source.name])
        log(
          `${source.name}: range ${formatRange(range)} (min/max of the data; set it with --range ${source.name}=LO:HI)`,
        );
      variables[source.name] = {
        kind: 'scalar',
        units: units[source.name] ?? source.metadata?.units ?? null,
        ...(source.metadata?.longName ? { longName: source.metadata.longName } : {}),
        range,
        encoding: 'uint8',
        missing: 0,
        frames: frameNames(source.name, frameCount),
      };
      encodings.push({ name: source.name, kind: 'scalar', range, components: [source.name] });
    }
    if (wind.length > 0) {
      const components = wind.map((name) => sources.find((source) => source.name === name));
      let range = ranges.wind;
      if (!range) {
        const extent = Math.max(
          ...components.map((source) => {
            const [low, high] = dataRange(summaries[sources.indexOf(source)], source.name);
            return Math.max(Math.abs(low), Math.abs(high));
          }),
        );
        range = [-extent, extent];
        log(
          `wind: range ${formatRange(range)} (symmetric over ${wind.join(', ')}; set it with --range wind=LO:HI)`,
        );
      }
      const windUnits = new Set(
        components.map(
          (source) => units[source.name] ?? units.wind ?? source.metadata?.units ?? null,
        ),
      );
      if (windUnits.size > 1)
        throw new InputError(
          `--wind ${wind.join(',')}: the components have different units (${[...windUnits].join(', ')})`,
        );
      variables.wind = {
        kind: 'vector',
        units: units.wind ?? [...windUnits][0],
        components: wind,
        range,
        encoding: 'rgb8',
        missing: [0, 0, 0],
        frames: frameNames('wind', frameCount),
      };
      encodings.push({ name: 'wind', kind: 'vector', range, components: wind });
      if (options.derived !== false) {
        const report = (done, total) =>
          progress({
            phase: 'speed',
            done,
            total,
            bytes: bytesRead,
            seconds: (performance.now() - started) / 1000,
          });
        const name = speedName('wind');
        const speed = await deriveSpeed(pool, {
          vector: 'wind',
          variables,
          frameCount,
          rawFile,
          range: ranges[name],
          report,
          log,
        });
        variables[name] = speed;
        encodings.push({ name, kind: 'scalar', range: speed.range, components: [name] });
      }
    }

    if (formats.zarr) checkStoreNames(encodings.map((encoding) => encoding.name));
    // without the atlas PNGs the frames are in the store alone
    if (!layout) for (const variable of Object.values(variables)) delete variable.frames;
    const times = frameTimes(sources, frameCount, options.dt);
    const startTime = sources.find((source) => source.metadata?.startTime)?.metadata.startTime;
    const dataset = {
      format: 'canyon-dataset',
      version: 1,
      name: options.name ?? path.basename(path.resolve(options.out)),
      grid,
      ...(layout ? { atlas: layout } : {}),
      times,
      ...(startTime ? { startTime } : {}),
      variables,
      sources: Object.fromEntries([
        ...sources.map((source) => [source.name, source.label]),
        ...derivedSources(variables),
      ]),
    };
    const timing = () => ({ bytes: bytesRead, seconds: (performance.now() - started) / 1000 });
    let results = layout
      ? await encodePngs(
          pool,
          { encodings, frameCount, layout, variables, grid, rawFile },
          output,
          {
            report: (done, total) => progress({ phase: 'encode', done, total, ...timing() }),
          },
        )
      : null;
    if (formats.zarr) {
      const zarrStarted = performance.now();
      const store = await writeStore(output.path(), dataset, {
        pool,
        encodings,
        rawFile,
        report: (done, total) => progress({ phase: 'zarr', done, total, ...timing() }),
      });
      log(
        `zarr: ${dataset.store.path}, ${dataset.store.levels} level(s), ${store.bricks} bricks, ` +
          `${(store.bytes / 1e6).toFixed(1)} MB in ${((performance.now() - zarrStarted) / 1000).toFixed(1)} s`,
      );
      results ??= store.results;
    }
    reportClamped(encodings, results, variables, warn);
    fs.rmSync(rawFolder, { recursive: true, force: true });
    return dataset;
  } finally {
    await pool?.close();
  }
}

/**
 * Before any frame is read: each grid a source declares (a NetCDF or ENVI-met header) within the
 * contract's limits, and room on the disk of --out for the frames spilled as float32.
 */
function checkBeforeReading(sources, frameCount, options, output) {
  const declaring = sources.filter((source) => source.metadata?.grid?.dimensions);
  for (const source of declaring)
    checkDeclaredGrid(
      `--var ${source.name}=${printablePath(source.label)}`,
      source.metadata.grid.dimensions,
    );
  if (declaring.length === 0) return;
  const { dimensions } = declaring[0].metadata.grid;
  // every variable's frames, and the wind's derived speed
  const spilled =
    sources.length + ((options.wind ?? []).length > 0 && options.derived !== false ? 1 : 0);
  checkFreeSpace(
    path.dirname(output.target),
    dimensions.reduce((a, b) => a * b, 4) * frameCount * spilled,
    `${spilled} × ${frameCount} frame(s) of ${dimensions.join('×')} cells`,
    options.out,
  );
}

/**
 * Pass 2 for the atlas PNGs: every frame of every encoding, on the pool; per encoding, per frame,
 * the encoder's counts.
 */
async function encodePngs(
  pool,
  { encodings, frameCount, layout, variables, grid, rawFile },
  output,
  { report },
) {
  const totalEncodes = frameCount * encodings.length;
  let encodes = 0;
  report(0, totalEncodes);
  for (const encoding of encodings) fs.mkdirSync(output.path(encoding.name), { recursive: true });
  return Promise.all(
    encodings.map((encoding) =>
      Promise.all(
        Array.from({ length: frameCount }, async (_, t) => {
          const result = await pool.run({
            type: 'encode',
            kind: encoding.kind,
            range: encoding.range,
            layout,
            // what a page given only the image needs to read it (Figure 2's wind atlas)
            variable: {
              name: encoding.name,
              kind: encoding.kind,
              units: variables[encoding.name].units ?? null,
              range: encoding.range,
              spacing: grid.spacing,
            },
            rawFiles: encoding.components.map((name) => rawFile(name, t)),
            pngFile: output.path(variables[encoding.name].frames[t]),
          });
          report(++encodes, totalEncodes);
          return result;
        }),
      ),
    ),
  );
}

/** Warns of the values clamped to their range, and notes their counts in each variable. */
function reportClamped(encodings, results, variables, warn) {
  encodings.forEach((encoding, n) => {
    const below = results[n].reduce((sum, r) => sum + r.below, 0);
    const above = results[n].reduce((sum, r) => sum + r.above, 0);
    if (below + above > 0) {
      const [low, high] = encoding.range;
      warn(
        `warning: ${encoding.name}: ${below} value(s) below ${low} and ${above} above ${high} ` +
          `were clamped to the range (widen --range ${encoding.name}=LO:HI to keep them)`,
      );
    }
    variables[encoding.name].clamped = { below, above };
  });
}

/**
 * The speed of the vector variable `vector` (one of `variables`), frame by frame from its
 * components' raw files into raw files of its own (rawFile(speedName(vector), t)): its scalar
 * variable, over `range` or the speeds' min/max, marked as derived from the vector.
 */
async function deriveSpeed(pool, { vector, variables, frameCount, rawFile, range, report, log }) {
  const name = speedName(vector);
  const { components, units } = variables[vector];
  let done = 0;
  report(0, frameCount);
  const summaries = await Promise.all(
    Array.from({ length: frameCount }, async (_, t) => {
      const summary = await pool.run({
        type: 'speed',
        rawFiles: components.map((component) => rawFile(component, t)),
        rawFile: rawFile(name, t),
      });
      report(++done, frameCount);
      return summary;
    }),
  );
  if (!range) {
    if (!summaries.some((summary) => summary.min <= summary.max))
      throw new InputError(
        `--wind ${components.join(',')}: every voxel misses a component, so there is no speed to derive; check the components (--no-derived leaves the speed out)`,
      );
    range = dataRange(summaries, name);
    log(
      `${name}: range ${formatRange(range)} (|${vector}| from ${components.join(', ')}; set it with --range ${name}=LO:HI, or --no-derived)`,
    );
  }
  return {
    kind: 'scalar',
    units,
    longName: `${vector} speed (derived from ${components.join(', ')})`,
    range,
    encoding: 'uint8',
    missing: 0,
    derivedFrom: { vector, quantity: SPEED_QUANTITY },
    frames: frameNames(name, frameCount),
  };
}

/** What each derived variable was made from, for `sources`. */
function derivedSources(variables) {
  return Object.entries(variables)
    .filter(([, variable]) => variable.derivedFrom)
    .map(([name, { derivedFrom }]) => {
      const { components } = variables[derivedFrom.vector];
      return [
        name,
        `|${derivedFrom.vector}| = sqrt(${components.map((c) => `${c}²`).join(' + ')}) of the float values, at conversion`,
      ];
    });
}

function defaultThreads() {
  return Math.max(1, Number(process.env.CANYON_THREADS) || os.availableParallelism());
}

function checkNames(variables, wind, ranges, units, derived) {
  const names = new Set();
  for (const { name } of variables) {
    if (!/^[A-Za-z_][\w-]*$/.test(name))
      throw new InputError(
        `--var ${name}=…: a name is letters, digits, _ and -, starting with a letter`,
      );
    if (names.has(name)) throw new InputError(`--var ${name}: given twice`);
    names.add(name);
  }
  if (wind.length > 0) {
    if (wind.length < 2 || wind.length > 3)
      throw new InputError(`--wind ${wind.join(',')}: give two or three variables, U,V[,W]`);
    for (const name of wind)
      if (!names.has(name))
        throw new InputError(
          `--wind: "${name}" is not one of the --var names (${[...names].join(', ')})`,
        );
    if (names.has('wind'))
      throw new InputError(
        '--var wind: the name "wind" is taken by the --wind vector; name the variable otherwise',
      );
    if (derived && names.has(speedName('wind')))
      throw new InputError(
        `--var ${speedName('wind')}: the name is taken by the speed derived from --wind; name the variable otherwise, or give --no-derived`,
      );
  }
  // the wind's derived speed takes a --range of its own
  const speed = derived && wind.length > 0 ? speedName('wind') : null;
  for (const name of Object.keys(ranges)) {
    if (!names.has(name) && !(name === 'wind' && wind.length > 0) && name !== speed)
      throw new InputError(`--range ${name}=…: no variable of that name`);
  }
  for (const name of Object.keys(units)) {
    if (!names.has(name) && !(name === 'wind' && wind.length > 0))
      throw new InputError(`--units ${name}=…: no variable of that name`);
  }
}

/** One grid for the whole dataset: every frame of every variable must have the same. */
function reconcileGrids(sources, summaries, options, log) {
  const first = summaries[0][0].grid;
  const describe = (grid) =>
    `${grid.dimensions.join('×')}${grid.spacing ? ` spacing ${grid.spacing.join(',')}` : ''}`;
  // the origins too: grids that differ only there (a staggered one) must not read the same
  const origins = (a, b) =>
    `(origin ${a.origin?.join(',') ?? 'none'} against ${b.origin?.join(',') ?? 'none'})`;
  // what the sources noted about their grids (a dropped ghost level, a rotation), once
  const notes = new Set(sources.flatMap((source) => source.metadata?.notes ?? []));
  for (const note of notes) log(note);
  sources.forEach((source, s) => {
    summaries[s].forEach((summary, t) => {
      const reference = s === 0 ? summaries[0][0].grid : first;
      const same =
        summary.grid.dimensions.every((n, a) => n === reference.dimensions[a]) &&
        sameVector(summary.grid.spacing, reference.spacing) &&
        sameVector(summary.grid.origin, reference.origin);
      if (!same) {
        const what = frameLabel(source.frames[t]);
        const against =
          s === 0
            ? `its first frame (${frameLabel(sources[0].frames[0])})`
            : `${sources[0].name} (${frameLabel(sources[0].frames[0])})`;
        throw new InputError(
          `${what}: grid ${describe(summary.grid)} differs from ${against}: ${describe(reference)} ` +
            `${origins(summary.grid, reference)}; ` +
            (s === 0
              ? 'all files of one variable must share one grid'
              : 'frames of all variables must match'),
        );
      }
    });
  });
  const spacing = options.spacing ?? first.spacing?.map((value) => value ?? 1) ?? [1, 1, 1];
  const origin = options.origin ?? first.origin?.map((value) => value ?? 0) ?? [0, 0, 0];
  if (!options.spacing && (!first.spacing || first.spacing.some((value) => value === null))) {
    log(
      `grid: the source gives no spacing${first.spacing ? ' on every axis' : ''}; using ${spacing.join(',')} (set it with --spacing DX,DY,DZ)`,
    );
  }
  // the first source whose format knows its grid before reading (a NetCDF or ENVI-met file)
  const known = sources.find((source) => source.metadata?.grid)?.metadata;
  const grid = {
    dimensions: first.dimensions,
    spacing,
    origin,
    crs: options.crs ?? known?.grid.crs ?? null,
  };
  if (known?.grid.levels && !options.spacing) grid.levels = known.grid.levels;
  if (known?.grid.rotation) grid.rotation = known.grid.rotation;
  // uneven layers at their heights (the box as tall as nz mean thicknesses), or levels for reference
  const metres = (value) => Math.round(value * 1000) / 1000;
  const layers = Array.isArray(grid.levels)
    ? `; ${grid.levels.length} uneven layers, centres ${grid.levels[0]} … ${grid.levels.at(-1)} m, ` +
      `top ${metres(spacing[2] * grid.dimensions[2])} m`
    : grid.levels
      ? `; levels in ${grid.levels.units || 'no units'} (for reference), drawn evenly spaced`
      : '';
  log(
    `grid: ${grid.dimensions.join('×')} cells of ${spacing.map(metres).join('×')}, origin ${origin.map(metres).join(',')}${grid.crs ? ` in ${grid.crs}` : ''}${layers}`,
  );
  return grid;
}

function sameVector(a, b) {
  if (!a || !b) return a === b;
  return a.every(
    (value, n) => value === b[n] || Math.abs(value - b[n]) <= 1e-6 * Math.max(1, Math.abs(value)),
  );
}

function dataRange(summaries, name) {
  const low = Math.min(...summaries.map((summary) => summary.min));
  const high = Math.max(...summaries.map((summary) => summary.max));
  if (!Number.isFinite(low))
    throw new InputError(`--var ${name}: every value is missing; nothing to show`);
  return [low, high];
}

function formatRange([low, high]) {
  return `${+low.toPrecision(7)}:${+high.toPrecision(7)}`;
}

function frameNames(name, count) {
  const digits = Math.max(3, String(count - 1).length);
  return Array.from({ length: count }, (_, t) => `${name}/${String(t).padStart(digits, '0')}.png`);
}

function frameTimes(sources, count, dt) {
  if (dt === undefined) {
    const axis = sources.find((source) => source.metadata?.times)?.metadata.times;
    if (axis) return axis;
  }
  const step = dt ?? 30;
  return Array.from({ length: count }, (_, t) => t * step);
}

/**
 * Whether every missing voxel of each scalar variable's first frame is one of the `hidden`
 * cells (buildings stand still; the frames of one simulation share their missing voxels).
 */
function hidesMissing(folder, dataset, hidden) {
  const scalars = Object.keys(dataset.variables ?? {}).filter(
    (variable) => dataset.variables[variable].kind === 'scalar',
  );
  if (!hidden || scalars.length === 0 || !dataset.atlas) return false;
  for (const name of scalars) {
    const codes = readFrameCodes(folder, dataset, name, 0);
    for (let n = 0; n < codes.length; n++) if (codes[n] === 0 && !hidden[n]) return false;
  }
  return true;
}
