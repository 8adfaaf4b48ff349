// One timed conversion of NetCDF variables in a process of its own, so that its peak RSS (all
// worker threads included) is the process's: prints {"seconds", "frames", "maxRssMB"} as JSON.
import { convertDataset } from '../convert/convertDataset.js';

const [out, file, names, wind] = process.argv.slice(2);
const started = performance.now();
const dataset = await convertDataset({
  out,
  variables: names.split(',').map((name) => ({ name, source: `${file}:${name}` })),
  wind: wind ? wind.split(',') : [],
});
const seconds = (performance.now() - started) / 1000;
process.stdout.write(
  `${JSON.stringify({ seconds, frames: dataset.times.length, maxRssMB: process.resourceUsage().maxRSS / 1024 })}\n`,
);
