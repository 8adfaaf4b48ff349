// npm run convert -- --inspect FILE…: what Canyon reads in each file, as it reads it (the format,
// dimensions, variables with their axes and staggering, the time axis, grid, CRS and fill), and a
// convert command to start from. It reads headers and coordinates, never a whole variable.
import { InputError } from '../support/InputError.js';
import { detectFormat, readHead, unknownFormatMessage } from '../formats/index.js';

/** @returns {Promise<string>} the report, one block per file */
export async function inspectFiles(files) {
  if (files.length === 0)
    throw new InputError('--inspect: name the files to inspect, e.g. --inspect run_3d.000.nc');
  const blocks = [];
  for (const file of files) blocks.push(await inspectFile(file));
  return `${blocks.join('\n')}`;
}

async function inspectFile(file) {
  const head = readHead(file);
  const format = detectFormat(head, file);
  if (!format) return `${unknownFormatMessage(file)}\n`;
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
    return inspectNamed(file, format, handle, variables);
  } finally {
    format.close(handle);
  }
}

/** A file with named variables (NetCDF, ENVI-met): each described as the converter would. */
function inspectNamed(file, format, handle, variables) {
  const described = variables.map((variable) => {
    try {
      return { variable, metadata: format.metadata(handle, variable.name, {}) };
    } catch (error) {
      if (error.name !== 'InputError') throw error;
      return { variable, error: error.message.replace(`${file}: `, '') };
    }
  });
  const readable = described.filter((entry) => entry.metadata);
  // the grid to convert on: the one with most cells, and of those the one most variables share
  const gridKey = (entry) => JSON.stringify(entry.metadata.grid);
  const counts = new Map();
  for (const entry of readable) {
    const cells = entry.metadata.grid.dimensions.reduce((a, b) => a * b, 1);
    const count = counts.get(gridKey(entry))?.count ?? 0;
    counts.set(gridKey(entry), { cells, count: count + 1 });
  }
  const main = [...counts].sort(([, a], [, b]) => b.cells - a.cells || b.count - a.count)[0]?.[0];
  const summary = format.summary?.(handle);
  const lines = [`${file}: ${format.name}${summary ? ` (${summary.format})` : ''}`];
  if (summary)
    lines.push(`  dimensions: ${summary.dimensions.map(([n, size]) => `${n} ${size}`).join(', ')}`);
  const reference = readable.find((entry) => gridKey(entry) === main)?.metadata;
  if (reference) lines.push(...gridLines(reference));
  lines.push('  variables:');
  for (const entry of described) lines.push(`    ${variableLine(entry, main, gridKey)}`);
  lines.push(
    `  suggested: ${suggestedCommand(
      file,
      readable.filter((e) => gridKey(e) === main),
    )}`,
  );
  return `${lines.join('\n')}\n`;
}

function gridLines(metadata) {
  const { dimensions, spacing, origin, crs, levels } = metadata.grid;
  const lines = [
    `  grid: ${dimensions.join('×')} cells of ${spacing.map((v) => v ?? '?').join('×')}` +
      `, origin ${origin.map((v) => v ?? '?').join(',')}, crs ${crs ?? 'none'}` +
      (Array.isArray(levels)
        ? `, ${levels.length} layers at ${levels[0]} … ${levels.at(-1)} m`
        : levels
          ? `, ${levels.values.length} levels (${levels.units || 'no units'})`
          : ''),
  ];
  const times = metadata.times;
  lines.push(
    times
      ? `  time: ${times.length} step(s), ${times[0]} … ${times[times.length - 1]} s` +
          (metadata.startTime ? ` from ${metadata.startTime}` : ', no start date')
      : '  time: none in the file (frames 30 s apart, or --dt SECONDS)',
  );
  for (const note of metadata.notes ?? []) lines.push(`  note: ${note}`);
  return lines;
}

function variableLine({ variable, metadata, error }, main, gridKey) {
  const head = `${variable.name}(${variable.dimensions.join(', ')})${variable.units ? ` ${variable.units}` : ''}`;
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
        grid.origin.map((v) => v ?? '?').join(','),
  ];
  return `${head}: ${parts.filter(Boolean).join('; ')}`;
}

function suggestedCommand(file, entries) {
  const names = entries.map((entry) => entry.variable.name);
  const vars = names.map((name) => `--var ${name}=${file}:${name}`).join(' ');
  const wind = [
    ['u', 'v', 'w'],
    ['U', 'V', 'W'],
  ]
    .map((set) => set.filter((name) => names.includes(name)))
    .find((set) => set.length >= 2);
  return `npm run convert -- --out OUT ${vars}${wind ? ` --wind ${wind.join(',')}` : ''}`;
}
