// npm run convert -- --inspect FILE…: what Canyon reads in each file, as it reads it (the format,
// dimensions, variables with their axes and staggering, the time axis, grid, CRS and fill), and a
// convert command to start from: the model's usual fields (inspectSuggestion.js), with a PALM
// run's static driver as its buildings. A static driver inspected itself is reported as the
// model input it is (inspectStaticDriver.js). It reads headers and coordinates, never a whole
// 3-D variable.
import { InputError } from '../support/InputError.js';
import { detectFormat, readHead, unknownFormatMessage } from '../formats/index.js';
import { openNetcdf } from '../formats/netcdf/netcdfFile.js';
import { isWrf } from '../formats/netcdf/wrf.js';
import { horizontalGrid, isPalmOutput, isStaticDriver } from './palmStaticDriver.js';
import { buildingsFor, palmFilesBeside, staticDriverReport } from './inspectStaticDriver.js';
import { suggestedCommand } from './inspectSuggestion.js';
import { reportCoordinate, reportNumber } from './reportNumber.js';

/** @returns {Promise<string>} the report, one block per file */
export async function inspectFiles(files) {
  if (files.length === 0)
    throw new InputError('--inspect: name the files to inspect, e.g. --inspect run_3d.000.nc');
  const blocks = [];
  // the folders looked through for PALM drivers, once each
  const folders = new Map();
  for (const file of files) blocks.push(await inspectFile(file, folders));
  return `${blocks.join('\n')}`;
}

async function inspectFile(file, folders) {
  const head = readHead(file);
  const format = detectFormat(head, file);
  if (!format) return `${unknownFormatMessage(file)}\n`;
  const facts =
    format.name === 'netcdf' ? await netcdfFacts(file, folders) : { model: format.name, notes: [] };
  if (facts.report) return facts.report;
  const handle = await format.open([file], { name: 'inspect', spec: file });
  try {
    const variables = format.variables(handle);
    if (variables.length === 0) {
      const glob = format.name === 'slices' ? "'FOLDER/*.png'" : "'FOLDER/*.txt'";
      return (
        `${file}: ${format.name} (${format.metadata(handle, null, {}).label}); one unnamed ` +
        `variable, its grid read when converting\n  suggested: npm run convert -- --out OUT ` +
        `--var NAME=${glob}${format.name === 'slices' ? ' --range NAME=LO:HI' : ''}\n`
      );
    }
    return inspectNamed(file, format, handle, variables, facts);
  } finally {
    format.close(handle);
  }
}

/**
 * What a NetCDF file is beyond its variables: a static driver (then its whole report), else its
 * model (for the usual fields) and, for PALM output, the driver beside it on its columns.
 */
async function netcdfFacts(file, folders) {
  const nc = await openNetcdf(file);
  try {
    if (isStaticDriver(nc))
      return { report: staticDriverReport(file, nc, await palmFilesBeside(file, folders)) };
    if (isWrf(nc)) return { model: 'wrf', notes: [] };
    if (!isPalmOutput(nc)) return { model: null, notes: [] };
    const { driver, notes } = buildingsFor(
      horizontalGrid(nc),
      await palmFilesBeside(file, folders),
    );
    return { model: 'palm', buildings: driver, notes };
  } finally {
    nc.close();
  }
}

/** A file with named variables (NetCDF, ENVI-met): each described as the converter would. */
function inspectNamed(file, format, handle, variables, facts) {
  const described = variables.map((variable) => {
    try {
      return { variable, metadata: format.metadata(handle, variable.name, {}) };
    } catch (error) {
      if (error.name !== 'InputError') throw error;
      return { variable, error: error.message.replace(`${file}: `, '') };
    }
  });
  const readable = described.filter((entry) => entry.metadata);
  const main = mainGrid(readable);
  const onMain = readable.filter((entry) => gridKey(entry) === main);
  const summary = format.summary?.(handle);
  const lines = [`${file}: ${format.name}${summary ? ` (${summary.format})` : ''}`];
  if (summary)
    lines.push(`  dimensions: ${summary.dimensions.map(([n, size]) => `${n} ${size}`).join(', ')}`);
  if (onMain[0]) lines.push(...gridLines(onMain[0].metadata));
  lines.push('  variables:');
  for (const entry of described) lines.push(`    ${variableLine(entry, main)}`);
  for (const note of facts.notes) lines.push(`  note: ${note}`);
  const { command, others } = suggestedCommand(
    file,
    onMain.map(({ variable, metadata }) => ({
      name: variable.name,
      longName: metadata.longName,
      units: metadata.units ?? variable.units,
    })),
    { model: facts.model, buildings: facts.buildings },
  );
  lines.push(`  suggested: ${command}`);
  if (others.length > 0)
    lines.push(
      `  (the usual fields only: ${others.length} other variable(s) on this grid above; add ` +
        'any with --var NAME=FILE:VARIABLE)',
    );
  return `${lines.join('\n')}\n`;
}

const gridKey = (entry) => JSON.stringify(entry.metadata.grid);

/** The grid to convert on: the one with most cells, and of those the one most variables share. */
function mainGrid(readable) {
  const counts = new Map();
  for (const entry of readable) {
    const cells = entry.metadata.grid.dimensions.reduce((a, b) => a * b, 1);
    const count = counts.get(gridKey(entry))?.count ?? 0;
    counts.set(gridKey(entry), { cells, count: count + 1 });
  }
  return [...counts].sort(([, a], [, b]) => b.cells - a.cells || b.count - a.count)[0]?.[0];
}

function gridLines(metadata) {
  const { dimensions, spacing, origin, crs, levels } = metadata.grid;
  const lines = [
    `  grid: ${dimensions.join('×')} cells of ${spacing.map((v) => reportNumber(v)).join('×')}` +
      `, origin ${origin.map(reportCoordinate).join(',')}, crs ${crs ?? 'none'}` +
      (Array.isArray(levels)
        ? `, ${levels.length} layers at ${reportNumber(levels[0])} … ${reportNumber(levels.at(-1))} m`
        : levels
          ? `, ${levels.values.length} levels (${levels.units || 'no units'})`
          : ''),
  ];
  const times = metadata.times;
  // the times on the scale of the longest, so that noise about 0 reads 0
  const scale = times ? Math.max(...times.map(Math.abs)) : 0;
  lines.push(
    times
      ? `  time: ${times.length} step(s), ${reportNumber(times[0], { scale })} … ` +
          `${reportNumber(times.at(-1), { scale })} s` +
          (metadata.startTime ? ` from ${metadata.startTime}` : ', no start date')
      : '  time: none in the file (frames 30 s apart, or --dt SECONDS)',
  );
  for (const note of metadata.notes ?? []) lines.push(`  note: ${note}`);
  return lines;
}

function variableLine({ variable, metadata, error }, main) {
  const named = metadata?.longName && metadata.longName !== variable.name;
  const head =
    `${variable.name}(${variable.dimensions.join(', ')})${variable.units ? ` ${variable.units}` : ''}` +
    (named ? ` "${metadata.longName}"` : '');
  if (error) return `${head}: not readable: ${error}`;
  // a NetCDF variable's description says more: its staggering and fill values
  const { description, grid } = metadata;
  const staggered = Object.entries(description?.staggered ?? {})
    .filter(([, dimension]) => dimension)
    .map(([axis, dimension]) => `${axis} on ${dimension}`);
  const fills = description?.packing.fills ?? [];
  const parts = [
    fills.length > 0 ? `fill ${fills.join(', ')}` : description ? 'no fill value' : null,
    staggered.length > 0 ? `staggered (${staggered.join(', ')}), averaged onto the cells` : null,
    gridKey({ metadata }) === main
      ? null
      : `on another grid: ${grid.dimensions.join('×')} origin ` +
        grid.origin.map(reportCoordinate).join(','),
  ];
  return `${head}: ${parts.filter(Boolean).join('; ')}`;
}
