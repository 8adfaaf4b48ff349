// Benchmark of `npm run convert` on large NetCDF files (issue 11, bounded memory at any size): a
// PALM-like run of 600 × 600 × 120 cells and 12 frames, theta and the staggered wind u, v, w in
// float32 (2.07 GB a variable), as NetCDF-3 (CDF-2) and as NetCDF-4. Reports seconds per frame and
// the peak RSS of the converting process for 1 frame and for 12, converting theta alone and theta
// with the wind (--wind u,v,w, destaggered). The inputs are generated once into .bench/ and
// reused; a 1-frame copy of each is written beside the 12-frame one.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { writePalmNetcdf3, writePalmNetcdf4 } from './palmLikeFiles.js';

const GRID = { nx: 600, ny: 600, nz: 120 };
const FRAMES = 12;
const here = path.dirname(new URL(import.meta.url).pathname);
const FORMATS = { netcdf3: writePalmNetcdf3, netcdf4: writePalmNetcdf4 };
const CASES = {
  theta: { names: 'theta', wind: '' },
  'theta+wind': { names: 'theta,u,v,w', wind: 'u,v,w' },
};

/** The input files (written once), by format and frame count. */
async function ensureInputs(folder, grid, frameCount) {
  const marker = path.join(folder, 'complete.json');
  const files = {};
  for (const format of Object.keys(FORMATS))
    for (const frames of [1, frameCount])
      files[`${format}.${frames}`] = path.join(folder, `palm-${format}-${frames}.nc`);
  const wanted = JSON.stringify({ grid, frames: frameCount });
  if (fs.existsSync(marker) && fs.readFileSync(marker, 'utf8') === wanted) return files;
  fs.rmSync(folder, { recursive: true, force: true });
  fs.mkdirSync(folder, { recursive: true });
  for (const [format, write] of Object.entries(FORMATS)) {
    for (const frames of [1, frameCount]) {
      const started = performance.now();
      await write(files[`${format}.${frames}`], { ...grid, frames });
      process.stderr.write(
        `convert-netcdf: wrote ${files[`${format}.${frames}`]} in ${((performance.now() - started) / 1000).toFixed(0)} s\n`,
      );
    }
  }
  fs.writeFileSync(marker, wanted);
  return files;
}

function timedConversion(out, file, { names, wind }) {
  const output = execFileSync(
    process.execPath,
    [path.join(here, 'convertNetcdfChild.js'), out, file, names, wind],
    { encoding: 'utf8' },
  );
  return JSON.parse(output.trim().split('\n').at(-1));
}

export async function convertNetcdfBench({ work = '.bench', grid = GRID, frames = FRAMES } = {}) {
  const files = await ensureInputs(path.join(work, 'convert-netcdf'), grid, frames);
  const out = path.join(work, 'convert-netcdf-output');
  const result = {
    part: 'convert-netcdf',
    grid: `${grid.nx}x${grid.ny}x${grid.nz}`,
    frames,
    fileGB: Object.fromEntries(
      Object.keys(FORMATS).map((format) => [
        format,
        +(fs.statSync(files[`${format}.${frames}`]).size / 1e9).toFixed(2),
      ]),
    ),
    threads: Math.min(frames, os.availableParallelism()),
  };
  for (const format of Object.keys(FORMATS)) {
    for (const [name, variables] of Object.entries(CASES)) {
      const row = {};
      for (const count of [1, frames]) {
        const run = timedConversion(out, files[`${format}.${count}`], variables);
        row[`s/frame (${count})`] = +(run.seconds / run.frames).toFixed(2);
        row[`peak RSS MB (${count})`] = +run.maxRssMB.toFixed(0);
      }
      result[`${format} ${name}`] = row;
    }
  }
  fs.rmSync(out, { recursive: true, force: true });
  return result;
}
