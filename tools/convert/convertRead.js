// Reading a conversion's volume, its first pass: each variable's source opened, every frame read
// in a worker and spilled as float32 (with its grid, range and count of missing values), one grid
// reconciled for the whole dataset, the cells inside the buildings made missing for
// --mask-buildings, and the frames' times. What it gives, describing the dataset takes.
import fs from 'node:fs';
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { resolveSource } from './sources.js';
import { frameLabel } from '../formats/index.js';
import { checkDeclaredGrid, checkFreeSpace } from './conversionLimits.js';
import { printablePath } from '../io/printable.js';
import { anomalyBases } from './derivedAnomaly.js';

/** Each --var's source opened (its format, frames and metadata), all with the same frames. */
export async function openSources(plan) {
  const sources = [];
  for (const { name, source } of plan.inputs) {
    sources.push(await resolveSource(name, source, { missing: plan.missing, axes: plan.axes }));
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
  return sources;
}

/**
 * Before any frame is read: each grid a source declares (a NetCDF or ENVI-met header) within the
 * contract's limits, and room on the disk of --out for the frames spilled as float32.
 */
export function checkBeforeReading(sources, plan, output) {
  const frameCount = sources[0].frames.length;
  // (the anomalies' names and --anomaly-from checked before anything is read)
  const anomalies = anomalyBases(plan, sources).length * (plan.anomalyFrom === null ? 1 : 2);
  const declaring = sources.filter((source) => source.metadata?.grid?.dimensions);
  for (const source of declaring)
    checkDeclaredGrid(
      `--var ${source.name}=${printablePath(source.label)}`,
      source.metadata.grid.dimensions,
    );
  if (declaring.length === 0) return;
  const { dimensions } = declaring[0].metadata.grid;
  // every variable's frames, the wind's derived speed and the anomalies
  const spilled = sources.length + (plan.wind.length > 0 && plan.derived ? 1 : 0) + anomalies;
  checkFreeSpace(
    path.dirname(output.target),
    dimensions.reduce((a, b) => a * b, 4) * frameCount * spilled,
    `${spilled} × ${frameCount} frame(s) of ${dimensions.join('×')} cells`,
    plan.out,
  );
}

/**
 * Pass 1 on the job's pool, and what the frames share: `{ sources, frameCount, summaries (per
 * source, per frame), grid, times, startTime }`. job: `{ pool, rawFile, meter, progress, log,
 * maskCells }` (convertDataset.js convertVolume).
 */
export async function readVolume(sources, plan, job) {
  const summaries = await readFrames(sources, plan, job);
  const grid = reconcileGrids(sources, summaries, plan, job.log);
  if (job.maskCells)
    maskRawFrames(sources, summaries, await job.maskCells(grid), job.rawFile, job.log);
  const frameCount = sources[0].frames.length;
  return {
    sources,
    frameCount,
    summaries,
    grid,
    times: frameTimes(sources, frameCount, plan.dt),
    startTime: sources.find((source) => source.metadata?.startTime)?.metadata.startTime,
  };
}

/** Every frame of every source read and spilled (rawFile(name, t)); per source, per frame, its summary. */
async function readFrames(sources, plan, { pool, rawFile, meter, progress }) {
  const total = sources[0].frames.length * sources.length;
  const report = meter.report('read');
  let done = 0;
  progress({ phase: 'read', done: 0, total, bytes: 0, seconds: 0 });
  return Promise.all(
    sources.map((source) =>
      Promise.all(
        source.frames.map(async (frame, t) => {
          const summary = await pool.run({
            type: 'read',
            frame,
            options: {
              missing: plan.missing,
              name: source.name,
              greyRange: plan.ranges[source.name],
            },
            rawFile: rawFile(source.name, t),
          });
          meter.bytes += summary.bytes;
          report(++done, total);
          return summary;
        }),
      ),
    ),
  );
}

/** One grid for the whole dataset: every frame of every variable must have the same. */
function reconcileGrids(sources, summaries, plan, log) {
  // what the sources noted about their grids (a dropped ghost level, a rotation), once
  const notes = new Set(sources.flatMap((source) => source.metadata?.notes ?? []));
  for (const note of notes) log(note);
  checkSameGrids(sources, summaries);
  const first = summaries[0][0].grid;
  const spacing = plan.spacing ?? first.spacing?.map((value) => value ?? 1) ?? [1, 1, 1];
  const origin = plan.origin ?? first.origin?.map((value) => value ?? 0) ?? [0, 0, 0];
  if (!plan.spacing && (!first.spacing || first.spacing.some((value) => value === null))) {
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
    crs: plan.crs ?? known?.grid.crs ?? null,
  };
  if (known?.grid.levels && !plan.spacing) grid.levels = known.grid.levels;
  if (known?.grid.rotation) grid.rotation = known.grid.rotation;
  log(describeGrid(grid));
  return grid;
}

/** Throws unless every frame's grid is the first frame's (of its source, and of the first). */
function checkSameGrids(sources, summaries) {
  const first = summaries[0][0].grid;
  const describe = (grid) =>
    `${grid.dimensions.join('×')}${grid.spacing ? ` spacing ${grid.spacing.join(',')}` : ''}`;
  // the origins too: grids that differ only there (a staggered one) must not read the same
  const origins = (a, b) =>
    `(origin ${a.origin?.join(',') ?? 'none'} against ${b.origin?.join(',') ?? 'none'})`;
  sources.forEach((source, s) => {
    summaries[s].forEach((summary, t) => {
      const reference = s === 0 ? summaries[0][0].grid : first;
      const same =
        summary.grid.dimensions.every((n, a) => n === reference.dimensions[a]) &&
        sameVector(summary.grid.spacing, reference.spacing) &&
        sameVector(summary.grid.origin, reference.origin);
      if (same) return;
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
    });
  });
}

/** The grid's line in the log: cells, spacing, origin, CRS, and uneven layers or levels. */
function describeGrid(grid) {
  const { spacing, origin } = grid;
  // uneven layers at their heights (the box as tall as nz mean thicknesses), or levels for reference
  const metres = (value) => Math.round(value * 1000) / 1000;
  const layers = Array.isArray(grid.levels)
    ? `; ${grid.levels.length} uneven layers, centres ${grid.levels[0]} … ${grid.levels.at(-1)} m, ` +
      `top ${metres(spacing[2] * grid.dimensions[2])} m`
    : grid.levels
      ? `; levels in ${grid.levels.units || 'no units'} (for reference), drawn evenly spaced`
      : '';
  return `grid: ${grid.dimensions.join('×')} cells of ${spacing.map(metres).join('×')}, origin ${origin.map(metres).join(',')}${grid.crs ? ` in ${grid.crs}` : ''}${layers}`;
}

function sameVector(a, b) {
  if (!a || !b) return a === b;
  return a.every(
    (value, n) => value === b[n] || Math.abs(value - b[n]) <= 1e-6 * Math.max(1, Math.abs(value)),
  );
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
  sources.forEach((source, s) =>
    summaries[s].forEach((summary, t) => {
      Object.assign(summary, maskRawFile(rawFile(source.name, t), hidden, band));
    }),
  );
  log(`--mask-buildings: ${cells} cells inside the buildings are missing in every frame`);
}

/** One spilled frame masked in place, band by band: its new min, max and count of missing. */
function maskRawFile(file, hidden, band) {
  const bytes = new Uint8Array(band.buffer);
  const fd = fs.openSync(file, 'r+');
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
  return { min, max, missing };
}

function frameTimes(sources, count, dt) {
  if (dt === undefined) {
    const axis = sources.find((source) => source.metadata?.times)?.metadata.times;
    if (axis) return axis;
  }
  const step = dt ?? 30;
  return Array.from({ length: count }, (_, t) => t * step);
}
