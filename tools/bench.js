#!/usr/bin/env node
// npm run bench [-- PART] [--json]: runs the benchmarks and prints their numbers, a table by
// default, one JSON line per part with --json. Parts: convert, convert-netcdf, buildings, render,
// streamlines (render takes --dataset DIR --size WxH --sd --window LO:HI --opacity --buildings 0|1
// --frames --rounds, and --style opacity|shaded|mip|iso|all with --iso CODE).
import { parseArgs } from 'node:util';
import os from 'node:os';
import { convertBench } from './bench/convertBench.js';
import { convertNetcdfBench } from './bench/convertNetcdfBench.js';
import { buildingsBench } from './bench/buildingsBench.js';
import { renderBench } from './bench/renderBench.js';
import { streamlinesBench } from './bench/streamlinesBench.js';

const PARTS = {
  convert: convertBench,
  'convert-netcdf': convertNetcdfBench,
  buildings: buildingsBench,
  render: renderBench,
  streamlines: streamlinesBench,
};

const RENDER_OPTIONS = [
  'dataset',
  'size',
  'sd',
  'window',
  'opacity',
  'buildings',
  'frames',
  'rounds',
  'style',
  'iso',
];
const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: {
    json: { type: 'boolean' },
    ...Object.fromEntries(RENDER_OPTIONS.map((name) => [name, { type: 'string' }])),
  },
});
const renderOptions = Object.fromEntries(
  RENDER_OPTIONS.filter((name) => values[name] !== undefined).map((name) => [name, values[name]]),
);
const chosen = positionals.length > 0 ? positionals : Object.keys(PARTS);
for (const part of chosen) {
  if (!PARTS[part]) {
    process.stderr.write(
      `error: no benchmark part "${part}"; parts: ${Object.keys(PARTS).join(', ')}\n`,
    );
    process.exit(1);
  }
}
const machine = `${os.cpus()[0]?.model ?? 'cpu'} × ${os.availableParallelism()}, ${(os.totalmem() / 2 ** 30).toFixed(0)} GiB, Node ${process.version}`;
if (!values.json) process.stdout.write(`Canyon benchmarks on ${machine}\n\n`);
for (const part of chosen) {
  const result = await PARTS[part](part === 'render' ? renderOptions : {});
  if (values.json) process.stdout.write(`${JSON.stringify({ ...result, machine })}\n`);
  else {
    const rows = Object.entries(result)
      .filter(([key]) => key !== 'part')
      .map(([key, value]) => [
        key,
        typeof value === 'object'
          ? Object.entries(value)
              .map(([k, v]) => `${k} ${v}`)
              .join(', ')
          : value,
      ]);
    const width = Math.max(...rows.map(([key]) => key.length));
    process.stdout.write(
      `${part}\n${rows.map(([key, value]) => `  ${key.padEnd(width)}  ${value}`).join('\n')}\n\n`,
    );
  }
}
