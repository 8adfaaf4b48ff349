// One timed buildings conversion in a process of its own: prints {"seconds", "buildings",
// "triangles", "maxRssMB"} as JSON.
import { convertDataset } from '../convert/convertDataset.js';

const [out, file, heightUnit] = process.argv.slice(2);
let summary = '';
const started = performance.now();
await convertDataset(
  { out, variables: [], buildings: file, heightUnit: heightUnit || undefined },
  { log: (line) => (summary += `${line}\n`), warn: () => {} },
);
const seconds = (performance.now() - started) / 1000;
const [, buildings, triangles] =
  /(\d+) buildings(?: \(\d+ parts\))?, (\d+) triangles/.exec(summary) ?? [];
process.stdout.write(
  `${JSON.stringify({ seconds, buildings: Number(buildings), triangles: Number(triangles), maxRssMB: process.resourceUsage().maxRSS / 1024 })}\n`,
);
