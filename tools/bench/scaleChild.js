// One scale dataset written in a process of its own (tools/bench/scaleBench.js), so that the
// peak RSS of writing it, its worker threads included, is the process's: first the store, whose
// peak is read before the PNG frames start, then the PNGs where the atlas fits. Prints one JSON
// line: { store: { seconds, bricks, bytes, peakRssMB }, png: { seconds, bytes, peakRssMB } | null }.
// usage: node scaleChild.js FOLDER NXxNYxNZ FRAMES [THREADS]
import { writeScaleDataset } from './scaleStore.js';

const [folder, size, frames, threads] = process.argv.slice(2);
const dimensions = size.split('x').map(Number);
if (!folder || dimensions.length !== 3 || !dimensions.every((n) => n > 0) || !(frames > 0)) {
  process.stderr.write('usage: node tools/bench/scaleChild.js FOLDER NXxNYxNZ FRAMES [THREADS]\n');
  process.exit(2);
}
const megabytes = () => process.resourceUsage().maxRSS / 1024;
let storePeak = null;
const written = await writeScaleDataset(folder, {
  dimensions,
  frames: Number(frames),
  threads: threads === undefined ? undefined : Number(threads),
  onStoreWritten: () => (storePeak = megabytes()),
});
process.stdout.write(
  `${JSON.stringify({
    store: { ...written.store, peakRssMB: storePeak },
    png: written.png && { ...written.png, peakRssMB: megabytes() },
  })}\n`,
);
