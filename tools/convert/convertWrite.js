// Writing a described dataset, the second pass: each spilled frame coded over its variable's
// range into the atlas PNGs and/or the Zarr store (in worker threads), the values clamped to a
// range reported, each scalar's exact values into the values store (unless --no-values), the
// streamlines traced in the wind's atlas, and dataset.json itself.
import fs from 'node:fs';
import { readPng } from '../io/pngFile.js';
import { vectorFieldFromAtlas } from '../../src/shared/flow/vectorField.js';
import { layerToHeight } from '../../src/shared/levels.js';
import { computeStreamlines } from '../../src/shared/flow/streamlines.js';
import { lineSetX3d } from '../../src/shared/flow/streamlineGeometry.js';
import { InputError } from '../support/InputError.js';
import { writeStore } from '../store/convertStore.js';
import { writeValues } from '../store/valuesStore.js';
import { DATASET_FILE, datasetJsonText } from '../../src/shared/dataset/contract.js';

const STREAMLINES_FOLDER = 'streamlines';

/**
 * The frames of `described` (convertDescribe.js describeVolume) coded from the spilled values of
 * `volume` into `output`. job: `{ pool, rawFile, meter, log, warn }`.
 */
export async function writeVolume(described, volume, output, job) {
  const { dataset, encodings, formats } = described;
  const { variables, grid } = dataset;
  const { pool, rawFile } = job;
  let results = formats.png
    ? await encodePngs(
        pool,
        { encodings, frameCount: volume.frameCount, layout: formats.png, variables, grid, rawFile },
        output,
        { report: job.meter.report('encode') },
      )
    : null;
  if (formats.zarr) {
    const started = performance.now();
    const store = await writeStore(output.path(), dataset, {
      pool,
      encodings,
      rawFile,
      report: job.meter.report('zarr'),
    });
    job.log(
      `zarr: ${dataset.store.path}, ${dataset.store.levels} level(s), ${store.bricks} bricks, ` +
        `${(store.bytes / 1e6).toFixed(1)} MB in ${((performance.now() - started) / 1000).toFixed(1)} s`,
    );
    results ??= store.results;
  }
  reportClamped(encodings, results, variables, job.warn);
  if (formats.values) await writeExactValues(dataset, output, job);
}

/** The scalars' exact float32 values (values.zarr), and a line saying their size. */
async function writeExactValues(dataset, output, job) {
  const started = performance.now();
  const written = await writeValues(output.path(), dataset, {
    pool: job.pool,
    rawFile: job.rawFile,
    report: job.meter.report('values'),
  });
  job.log(
    `values: ${dataset.values.path}, ${written.chunks} chunks of ${dataset.values.chunk.join('×')}, ` +
      `${(written.bytes / 1e6).toFixed(1)} MB in ${((performance.now() - started) / 1000).toFixed(1)} s ` +
      '(exact float32 for the probe and plots; --no-values leaves them out)',
  );
}

/** dataset.json in the output folder, validated first (throws DatasetError). */
export function writeDatasetJson(dataset, output) {
  fs.writeFileSync(output.path(DATASET_FILE), datasetJsonText(dataset));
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
 * One X3D line set per frame of the dataset's wind (streamlines/NNN.x3d, in the grid frame:
 * metres east, north, up from the origin, as buildings.x3d), listed in dataset.json. The lines
 * come from the decoded atlas, as the page decodes it, so both draw the same lines.
 */
export function writeStreamlines(dataset, output, given, log) {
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
  fs.mkdirSync(output.path(STREAMLINES_FOLDER), { recursive: true });
  let range = given.speedRange ?? null;
  dataset.streamlines = wind.frames.map((frame, t) => {
    const options = { ...given, speedRange: range ?? undefined };
    const result = traceFrame(dataset, wind, frame, output.path(frame), options);
    // one colour scale for every frame: the first frame's
    range ??= result.range;
    const file = `${STREAMLINES_FOLDER}/${String(t).padStart(3, '0')}.x3d`;
    fs.writeFileSync(
      output.path(file),
      lineSetX3d(result.lines, result.toFrame, range, {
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

/**
 * The streamlines of one frame of the wind (its atlas PNG `frame`, at `pngFile`), and `toFrame`:
 * voxel coordinates to the grid frame.
 */
function traceFrame(dataset, wind, frame, pngFile, options) {
  const { spacing, dimensions } = dataset.grid;
  const image = readPng(pngFile);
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
    result = computeStreamlines(field, options, frame);
  } catch (error) {
    throw new InputError(`--streamlines: ${error.message}`);
  }
  const toFrame = ([x, y, z]) => [
    x * spacing[0],
    y * spacing[1],
    levels ? layerToHeight(levels, z) : z * spacing[2],
  ];
  return { ...result, toFrame };
}
