// One timed conversion in a process of its own, so that its peak RSS (all worker threads
// included) is the process's: prints {"seconds", "maxRssMB"} as JSON.
import { convertDataset } from '../convert/convertDataset.js';

const [out, source] = process.argv.slice(2);
const started = performance.now();
const dataset = await convertDataset({
  out,
  variables: [{ name: 'temperature', source }],
  units: { temperature: 'K' },
});
const seconds = (performance.now() - started) / 1000;
process.stdout.write(
  `${JSON.stringify({ seconds, frames: dataset.times.length, maxRssMB: process.resourceUsage().maxRSS / 1024 })}\n`,
);
