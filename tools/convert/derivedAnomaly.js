// The level anomaly of a stratified field, derived at conversion: each voxel's value less the
// mean of its level's valid cells in that frame. θ, temperature and humidity vary mostly with
// height, so over their whole range a level near the ground spans two or three of the 254 codes
// and no transfer function shows the street-level structure; the anomaly, what meteorologists
// plot, takes the layering out and keeps the rest, coded over a range of its own, symmetric about
// 0 so that 0 is a code's centre (and the viewer's diverging map is centred on it). It is computed
// from the float32 values as spilled (not from the 8-bit codes), a band of voxels at a time, in
// two passes over the frame (the levels' means, then the anomalies); missing where the value is,
// and a level with no valid cell is all missing. Made by default for each converted variable that
// is θ, temperature or humidity (src/shared/usualFields.js), for any other scalar with
// --anomaly NAME, never by default with --no-anomaly; --anomaly-from FRAME adds the change from
// a frame beside each (derivedChange.js).
import { InputError } from '../support/InputError.js';
import { usualField } from '../../src/shared/usualFields.js';
import { eachRawBand, summarise } from './rawBands.js';
import { speedName } from './derivedSpeed.js';
import { changeJob, changeName } from './derivedChange.js';

/** The quantity `derivedFrom` names, and the derived variable's name for a scalar. */
export const ANOMALY_QUANTITY = 'level-anomaly';
export const anomalyName = (name) => `${name}_anomaly`;

/** The usual fields that are stratified: an anomaly of theirs is made unless --no-anomaly. */
const STRATIFIED = ['potential temperature', 'temperature', 'humidity'];

/**
 * Writes the level anomaly of one frame (`sourceFile`, float32 in voxel order, NaN missing) to
 * `rawFile`, and returns its range and count of missing voxels: { min, max, missing } (min > max
 * when every voxel is missing).
 * @param {{ sourceFile: string, rawFile: string, dimensions: number[] }} task
 * @param {number} [bandVoxels] about how many voxels a band holds (atlasEncoder.js BAND_VOXELS)
 */
export function writeAnomalyFrame({ sourceFile, rawFile, dimensions }, bandVoxels) {
  const [nx, ny, nz] = dimensions;
  const layer = nx * ny;
  const sums = new Float64Array(nz);
  const counts = new Float64Array(nz);
  const count = eachRawBand([sourceFile], { bandVoxels }, ([values], length, first) =>
    eachLevelRun(first, length, layer, (k, from, to) => {
      for (let n = from; n < to; n++) {
        const value = values[n];
        if (value === value) {
          sums[k] += value;
          counts[k]++;
        }
      }
    }),
  );
  if (count !== layer * nz)
    throw new Error(`${sourceFile}: ${4 * count} bytes, not the ${4 * layer * nz} of its grid`);
  // (a level without a valid cell has a NaN mean: all of it missing)
  const means = sums.map((sum, k) => (counts[k] > 0 ? sum / counts[k] : NaN));
  const summary = { min: Infinity, max: -Infinity, missing: 0 };
  let anomaly = null;
  eachRawBand([sourceFile], { output: rawFile, bandVoxels }, ([values], length, first) => {
    anomaly ??= new Float32Array(values.length);
    eachLevelRun(first, length, layer, (k, from, to) => {
      for (let n = from; n < to; n++) anomaly[n] = values[n] - means[k];
    });
    // the range of the anomalies as stored (float32), which the encoder reads back
    summarise(anomaly, length, summary);
    return anomaly;
  });
  return summary;
}

/** visit(k, from, to) for each run of a band's voxels (from `first`, `length` of them) in level k. */
function eachLevelRun(first, length, layer, visit) {
  for (let n = 0; n < length;) {
    const k = Math.floor((first + n) / layer);
    const end = Math.min(length, (k + 1) * layer - first);
    visit(k, n, end);
    n = end;
  }
}

/** The dataset's scalars that an anomaly may be made of: the --var names less the wind's, its speed. */
function scalarNames({ inputs, wind, derived }) {
  const names = inputs.map(({ name }) => name).filter((name) => !wind.includes(name));
  if (derived && wind.length > 0) names.push(speedName('wind'));
  return names;
}

/** The names --range may give a range of besides the variables: every anomaly and change. */
export function derivedRangeNames(plan) {
  return new Set(scalarNames(plan).flatMap((name) => [anomalyName(name), changeName(name)]));
}

/** Throws InputError unless each --anomaly NAME is a scalar of the dataset. */
export function checkAnomalyNames(plan) {
  const scalars = scalarNames(plan);
  for (const name of plan.anomalyNames) {
    if (scalars.includes(name)) continue;
    const why = plan.wind.includes(name)
      ? `"${name}" is a component of --wind ${plan.wind.join(',')}, not a scalar of the dataset`
      : `"${name}" is not one of the dataset's scalars`;
    throw new InputError(
      `--anomaly ${plan.anomalyNames.join(',')}: ${why}; give some of ${scalars.join(', ') || 'none (the dataset has no scalar)'}`,
    );
  }
}

/**
 * The variables given an anomaly, in the order of the --var names (the wind's speed last): each
 * stratified scalar unless --no-anomaly, and each --anomaly NAME. Throws InputError when a name
 * it would make is taken, or --anomaly-from is past the frames.
 * @param {object} plan the conversion's plan (convertPlan.js)
 * @param {{ name: string, metadata?: object, frames: any[] }[]} sources the opened --var sources
 */
export function anomalyBases(plan, sources) {
  const stratified = new Set(
    sources.filter((source) => plan.anomaly && isStratified(source, plan)).map((s) => s.name),
  );
  const bases = scalarNames(plan).filter(
    (name) =>
      (stratified.has(name) && !plan.wind.includes(name)) || plan.anomalyNames.includes(name),
  );
  const taken = new Set([...sources.map((source) => source.name), ...scalarNames(plan)]);
  if (plan.wind.length > 0) taken.add('wind');
  checkAnomalyFrom(plan, bases, sources[0]?.frames.length ?? 0);
  for (const base of bases) {
    const made = [anomalyName(base), ...(plan.anomalyFrom === null ? [] : [changeName(base)])];
    for (const name of made.filter((each) => taken.has(each)))
      throw new InputError(
        `--var ${name}: the name is taken by the ${name === anomalyName(base) ? 'anomaly' : 'change'} derived from ${base}; name the variable otherwise, or ` +
          (plan.anomalyNames.includes(base)
            ? `leave ${base} out of --anomaly`
            : 'give --no-anomaly'),
      );
  }
  return bases;
}

/** --anomaly-from FRAME: a frame of the run, and some variable to take the change of. */
function checkAnomalyFrom({ anomalyFrom }, bases, frames) {
  if (anomalyFrom === null) return;
  if (bases.length === 0)
    throw new InputError(
      `--anomaly-from ${anomalyFrom}: no variable gets an anomaly (none is θ, temperature or humidity, or --no-anomaly); name one with --anomaly NAME`,
    );
  if (anomalyFrom >= frames)
    throw new InputError(
      `--anomaly-from ${anomalyFrom}: the run has ${frames} frame(s), 0 … ${frames - 1}; choose one of them`,
    );
}

/** Whether a source is θ, temperature or humidity, by its --var name, its file's name for it or its long name. */
function isStratified(source, plan) {
  // model output (PALM, WRF, DALES, CF NetCDF), where a stratified atmosphere is what is simulated;
  // a text dump or an image stack gets one only when asked for (--anomaly)
  if (source.frames?.[0]?.kind !== 'netcdf') return false;
  const hint = { longName: source.metadata?.longName, units: source.metadata?.units };
  const spec = plan.inputs.find((input) => input.name === source.name)?.source ?? '';
  const inFile = /:([^:/\\]+)$/.exec(spec)?.[1];
  return [source.name, inFile]
    .filter(Boolean)
    .some((name) => STRATIFIED.includes(usualField(name, hint)));
}

/** The anomaly of `base` (its variable `entry`): what describing it and a frame's task need. */
function anomalyJob(base, entry, { plan, rawFile, dimensions }) {
  const name = anomalyName(base);
  const leaveOut = plan.anomalyNames.includes(base)
    ? `leave ${base} out of --anomaly`
    : 'give --no-anomaly to leave it out';
  return {
    name,
    base,
    longName: `${entry.longName ?? base} anomaly (minus the horizontal mean of its level)`,
    derivedFrom: { variable: base, quantity: ANOMALY_QUANTITY },
    source: `${base} − the mean of its level's valid cells in each frame, of the float values, at conversion`,
    leaveOut,
    task: (t) => ({
      type: 'anomaly',
      sourceFile: rawFile(base, t),
      rawFile: rawFile(name, t),
      dimensions,
    }),
  };
}

/**
 * The anomalies of `bases` (anomalyBases), and their changes from --anomaly-from's frame, each
 * frame a task on the pool whose raw file is rawFile(name, t): per derived variable `{ name,
 * variable, source }`, the variable's entry (without its frames) over its --range or a range
 * symmetric about 0 over every frame, marked as derived from its base, and its `sources` text.
 */
export async function deriveAnomalies(pool, context) {
  const { plan, bases, variables, frameCount, report, log } = context;
  const jobs = bases.flatMap((base) => [
    anomalyJob(base, variables[base], context),
    ...(plan.anomalyFrom === null ? [] : [changeJob(base, variables[base], context)]),
  ]);
  const total = jobs.length * frameCount;
  let done = 0;
  if (total > 0) report(0, total);
  return Promise.all(
    jobs.map(async (job) => {
      const summaries = await Promise.all(
        Array.from({ length: frameCount }, async (_, t) => {
          const summary = await pool.run(job.task(t));
          report(++done, total);
          return summary;
        }),
      );
      const range = plan.ranges[job.name] ?? symmetricRange(job, summaries, log);
      const { name, base, longName, derivedFrom, source } = job;
      const variable = { kind: 'scalar', units: variables[base].units ?? null, longName, range };
      Object.assign(variable, { encoding: 'uint8', missing: 0, derivedFrom });
      return { name, variable, source };
    }),
  );
}

/** [−m, m], m the largest |value| of any frame (logged), so that 0 is the centre of a code. */
function symmetricRange(job, summaries, log) {
  const valid = summaries.filter((summary) => summary.min <= summary.max);
  if (valid.length === 0)
    throw new InputError(
      `${job.name}: every voxel of every frame is missing, so there is nothing to derive from ${job.base}; check ${job.base}, or ${job.leaveOut}`,
    );
  const extent = Math.max(...valid.map(({ min, max }) => Math.max(Math.abs(min), Math.abs(max))));
  log(
    `${job.name}: range ±${+extent.toPrecision(7)} (symmetric about 0; set it with --range ${job.name}=LO:HI; ${job.leaveOut})`,
  );
  return [-extent, extent];
}
