// Describing a read volume: each variable's entry in dataset.json (kind, units, range over the
// data or as given, encoding, frames), the wind vector and its derived speed, the level anomalies
// of the stratified fields (derivedAnomaly.js), the output formats
// and the atlas layout, and the dataset description itself (the contract's newDataset), with the
// encodings the writing codes the spilled frames by.
import { InputError } from '../support/InputError.js';
import { checkStoreNames, outputFormats } from '../store/convertStore.js';
import { newDataset } from '../../src/shared/dataset/contract.js';
import { SPEED_QUANTITY, speedName } from './derivedSpeed.js';
import { anomalyBases, deriveAnomalies } from './derivedAnomaly.js';

/**
 * The dataset description of `volume` (convertRead.js readVolume), not yet written:
 * `{ dataset, encodings, formats }`; formats.png is the atlas layout (null: the grid is too
 * large for one), formats.zarr whether the store is written, formats.values whether the
 * scalars' exact values are (values.zarr).
 */
export async function describeVolume(plan, volume, job) {
  const { sources, grid, frameCount } = volume;
  const formats = { ...outputFormats(grid.dimensions, plan.format), values: plan.values };
  const variables = {};
  const encodings = [];
  // each variable, and the encoding its frames are coded by (of the spilled `components`)
  const add = (name, variable, components) => {
    variables[name] = variable;
    encodings.push({ name, kind: variable.kind, range: variable.range, components });
  };
  for (const source of sources.filter((each) => !plan.wind.includes(each.name)))
    add(source.name, scalarVariable(source, plan, volume, job.log), [source.name]);
  if (plan.wind.length > 0) {
    add('wind', windVariable(plan, volume, job.log), plan.wind);
    const name = speedName('wind');
    if (plan.derived) {
      const speed = await deriveSpeed(job.pool, {
        vector: 'wind',
        variables,
        frameCount,
        rawFile: job.rawFile,
        range: plan.ranges[name],
        report: job.meter.report('speed'),
        log: job.log,
      });
      add(name, speed, [name]);
    }
  }
  // the level anomalies (and changes from a frame) of θ, T, q and of --anomaly's names
  const anomalies = await deriveAnomalies(job.pool, {
    plan,
    bases: anomalyBases(plan, sources),
    variables,
    frameCount,
    times: volume.times,
    dimensions: grid.dimensions,
    rawFile: job.rawFile,
    report: job.meter.report('anomaly'),
    log: job.log,
  });
  for (const { name, variable } of anomalies)
    add(name, { ...variable, frames: frameNames(name, frameCount) }, [name]);
  if (formats.zarr) checkStoreNames(encodings.map((encoding) => encoding.name));
  // without the atlas PNGs the frames are in the store alone
  if (!formats.png) for (const variable of Object.values(variables)) delete variable.frames;
  const dataset = newDataset(plan.name, {
    grid,
    atlas: formats.png,
    times: volume.times,
    startTime: volume.startTime,
    variables,
    sources: Object.fromEntries([
      ...sources.map((source) => [source.name, source.label]),
      ...derivedSources(variables),
      ...anomalies.map(({ name, source }) => [name, source]),
    ]),
  });
  return { dataset, encodings, formats };
}

/** A scalar variable: its range given, or the min/max over all frames ignoring missing values. */
function scalarVariable(source, plan, { sources, summaries, frameCount }, log) {
  const range =
    plan.ranges[source.name] ?? dataRange(summaries[sources.indexOf(source)], source.name);
  if (!plan.ranges[source.name])
    log(
      `${source.name}: range ${formatRange(range)} (min/max of the data; set it with --range ${source.name}=LO:HI)`,
    );
  return {
    kind: 'scalar',
    units: plan.units[source.name] ?? source.metadata?.units ?? null,
    ...(source.metadata?.longName ? { longName: source.metadata.longName } : {}),
    range,
    encoding: 'uint8',
    missing: 0,
    frames: frameNames(source.name, frameCount),
  };
}

/** The wind vector of --wind's components: a symmetric range over them, and their one unit. */
function windVariable(plan, { sources, summaries, frameCount }, log) {
  const { wind, ranges, units } = plan;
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
    components.map((source) => units[source.name] ?? units.wind ?? source.metadata?.units ?? null),
  );
  if (windUnits.size > 1)
    throw new InputError(
      `--wind ${wind.join(',')}: the components have different units (${[...windUnits].join(', ')})`,
    );
  return {
    kind: 'vector',
    units: units.wind ?? [...windUnits][0],
    components: wind,
    range,
    encoding: 'rgb8',
    missing: [0, 0, 0],
    frames: frameNames('wind', frameCount),
  };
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

/** What each variable derived from a vector was made from, for `sources`. */
function derivedSources(variables) {
  return Object.entries(variables)
    .filter(([, variable]) => variable.derivedFrom?.vector)
    .map(([name, { derivedFrom }]) => {
      const { components } = variables[derivedFrom.vector];
      return [
        name,
        `|${derivedFrom.vector}| = sqrt(${components.map((c) => `${c}²`).join(' + ')}) of the float values, at conversion`,
      ];
    });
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
