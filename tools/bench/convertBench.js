// Benchmark of `npm run convert` on the case: 12 frames of one variable on a 250×250×25
// grid, as Fortran E15.7 text dumps (about 95 MB a frame). Reports seconds per frame (amortised
// over the 12), MB/s, and the peak RSS of the converting process for 1 and for 12 frames (memory
// must not grow with the frame count). The input is generated once into .bench/ and reused.
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { WorkerPool } from '../support/workerPool.js';
import { SAMPLE_GRID } from '../sample.js';

const FRAMES = 12;
const here = path.dirname(new URL(import.meta.url).pathname);

async function ensureInput(folder) {
  const marker = path.join(folder, 'complete.json');
  if (fs.existsSync(marker)) return;
  fs.rmSync(folder, { recursive: true, force: true });
  fs.mkdirSync(folder, { recursive: true });
  const pool = new WorkerPool(new URL('../sample/sampleWorker.js', import.meta.url), 2);
  try {
    await Promise.all(
      Array.from({ length: FRAMES }, (_, frame) =>
        pool.run({
          grid: SAMPLE_GRID,
          seed: 20121,
          frame,
          seconds: 30 * frame,
          folder,
          format: 'E15.7',
          variables: ['temperature'],
        }),
      ),
    );
  } finally {
    await pool.close();
  }
  fs.writeFileSync(marker, JSON.stringify({ grid: SAMPLE_GRID, frames: FRAMES }));
}

function timedConversion(out, source) {
  const output = execFileSync(process.execPath, [path.join(here, 'convertChild.js'), out, source], {
    encoding: 'utf8',
  });
  return JSON.parse(output.trim().split('\n').at(-1));
}

export async function convertBench({ work = '.bench' } = {}) {
  const input = path.join(work, 'convert-input');
  await ensureInput(input);
  const files = fs
    .readdirSync(input)
    .filter((name) => name.endsWith('.txt'))
    .sort();
  const bytes = files.reduce((sum, name) => sum + fs.statSync(path.join(input, name)).size, 0);
  const out = path.join(work, 'convert-output');
  const one = timedConversion(out, path.join(input, files[0]));
  const all = timedConversion(out, `${input}/temperature_*.txt`);
  fs.rmSync(out, { recursive: true, force: true });
  return {
    part: 'convert',
    grid: SAMPLE_GRID.dimensions.join('x'),
    frames: all.frames,
    megabytesPerFrame: +(bytes / files.length / 1e6).toFixed(1),
    secondsPerFrame: +(all.seconds / all.frames).toFixed(3),
    megabytesPerSecond: +(bytes / 1e6 / all.seconds).toFixed(1),
    peakRssMB: +all.maxRssMB.toFixed(0),
    peakRssOneFrameMB: +one.maxRssMB.toFixed(0),
    secondsOneFrame: +one.seconds.toFixed(3),
    threads: Math.min(all.frames, (await import('node:os')).availableParallelism()),
  };
}
