#!/usr/bin/env node
// npm run bench [-- PART] [--json]: runs the benchmarks and prints their numbers, a table by
// default, one JSON line per part with --json. Parts: convert, convert-netcdf, buildings, render,
// streamlines, scale (render takes --dataset DIR --size WxH --sd --window LO:HI --opacity --buildings 0|1
// --frames --rounds, and --style opacity|shaded|mip|iso|all with --iso CODE). scale is not run by
// default (it writes gigabytes and takes long): `npm run bench -- scale` generates the procedural
// 250×250×25, 1000×1000×200 and 2048×2048×512 datasets, --sizes 250,1000 picks some of them
// and --frames N (default 12) sets their frame count to shorten a run.
import { parseArgs } from 'node:util';
import os from 'node:os';
import { convertBench } from './bench/convertBench.js';
import { convertNetcdfBench } from './bench/convertNetcdfBench.js';
import { buildingsBench } from './bench/buildingsBench.js';
import { renderBench } from './bench/renderBench.js';
import { streamlinesBench } from './bench/streamlinesBench.js';
import { scaleBench } from './bench/scaleBench.js';

const PARTS = {
  convert: convertBench,
  'convert-netcdf': convertNetcdfBench,
  buildings: buildingsBench,
  render: renderBench,
  streamlines: streamlinesBench,
  scale: scaleBench,
};
// parts run only when named
const ON_REQUEST = ['scale'];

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
const USAGE = `Usage: npm run bench [-- PART …] [--json] [render's options] [scale's options]
  parts: ${Object.keys(PARTS).join(', ')} (all but ${ON_REQUEST.join(', ')} by default)
  render: --dataset DIR --size WxH --sd STEP --window LO:HI --opacity A --buildings 0|1
          --frames N --rounds N --style opacity|shaded|mip|iso|all --iso CODE
  scale:  --sizes 250,1000,2048 --frames N
`;
let parsed;
try {
  parsed = parseArgs({
    allowPositionals: true,
    options: {
      help: { type: 'boolean' },
      json: { type: 'boolean' },
      sizes: { type: 'string' },
      ...Object.fromEntries(RENDER_OPTIONS.map((name) => [name, { type: 'string' }])),
    },
  });
} catch (error) {
  // an unknown or malformed option: said as a user reads it, with the usage
  process.stderr.write(`error: ${error.message.split('. ')[0]}\n\n${USAGE}`);
  process.exit(1);
}
const { values, positionals } = parsed;
if (values.help) {
  process.stdout.write(USAGE);
  process.exit(0);
}
const renderOptions = Object.fromEntries(
  RENDER_OPTIONS.filter((name) => values[name] !== undefined).map((name) => [name, values[name]]),
);
const chosen =
  positionals.length > 0
    ? positionals
    : Object.keys(PARTS).filter((part) => !ON_REQUEST.includes(part));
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
  const options = {
    render: renderOptions,
    scale: { sizes: values.sizes, frames: values.frames },
  };
  const result = await PARTS[part](options[part] ?? {});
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
