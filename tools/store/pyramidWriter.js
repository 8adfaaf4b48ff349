// Writes one frame of one variable into the Zarr store: its codes at every level of detail, brick
// by brick, and each level's per-brick min/max codes. The frame is never held whole: bricks go in
// runs along x, level 0's read from the spilled float32 frame (one read per row of a run), and
// each coarser level's run is reduced from the finer runs it covers as soon as they are done
// (levelReduction.js), then written and dropped. So a worker holds about two runs per level
// whatever the grid: a few tens of MB for a vector's three components. At most one run per level
// is alive at a time, so each level's buffer is reused from run to run: the task leaves little
// garbage behind for V8 to free late. A caller with no raw frame (the scale benchmark's
// procedural source, tools/bench/scaleField.js) passes `levelZero` instead of `rawFiles`: a
// function that fills each level-0 run's values; everything from the codes on is the same.
import fs from 'node:fs';
import { encodeScalarField, encodeVectorField } from '../../src/shared/valueEncoding.js';
import { storeLevelDimensions } from '../../src/shared/dataset/contract.js';
import { readFully } from '../convert/atlasEncoder.js';
import { reduceRun } from './levelReduction.js';
import { cutBrick, encodeChunk } from './brickChunks.js';
import { writeChunk } from './zarrJson.js';

/** Bricks along x in one run at level 0 (halved at each coarser level, down to 1). */
export const RUN_BRICKS = 8;

/**
 * @param {object} task
 * @param {string[]} task.rawFiles the frame's float32 files, one per component
 * @param {(field: Float32Array, component: number, first: number[], width: number) => void}
 *   [task.levelZero] instead of rawFiles: fills one component of the level-0 run whose first
 *   voxel is `first` ([x, y, z]): `field` is brick × brick × width values (z, y, x; x fastest),
 *   NaN (missing) beforehand, and only its voxels inside the grid are filled
 * @param {number} [task.components] with levelZero: the components it fills (default: a
 *   scalar's 1, a vector's 3)
 * @param {'scalar' | 'vector'} task.kind @param {[number, number]} task.range
 * @param {number} task.t the frame @param {number[]} task.dimensions [nx, ny, nz]
 * @param {number} task.brick @param {string[]} task.arrays each level's array folder
 * @param {string[]} task.minmax each level's min/max array folder @param {number} task.gzip
 * @returns {{ bricks: number, bytes: number, below: number, above: number }} the chunks
 *   written, their size, and the values clamped to the range
 */
export function writeFramePyramid(task) {
  const { brick, dimensions, arrays } = task;
  const channels = task.kind === 'vector' ? 3 : 1;
  const levels = storeLevelDimensions(dimensions, arrays.length).map((size) => ({
    size,
    bricks: size.map((n) => Math.ceil(n / brick)),
  }));
  const fds = task.levelZero ? [] : task.rawFiles.map((file) => fs.openSync(file, 'r'));
  const state = {
    ...task,
    channels,
    levels,
    fds,
    written: { bricks: 0, bytes: 0, below: 0, above: 0 },
    buffers: { fields: [], mixed: null, levels: [], brick: null },
    // per level: channels × bricks z × y × x × [min, max]
    ranges: levels.map(
      ({ bricks }) => new Uint8Array(channels * bricks[0] * bricks[1] * bricks[2] * 2),
    ),
  };
  try {
    if (!task.levelZero) checkRawSizes(state);
    const top = levels.length - 1;
    const [nbx, nby, nbz] = levels[top].bricks;
    const count = runBricks(top);
    for (let bz = 0; bz < nbz; bz++)
      for (let by = 0; by < nby; by++)
        for (let bx = 0; bx < nbx; bx += count)
          buildRun(state, top, [bx, by, bz], Math.min(count, nbx - bx));
  } finally {
    for (const fd of fds) fs.closeSync(fd);
  }
  state.ranges.forEach((ranges, level) => {
    const indices = [task.t, ...(channels === 3 ? [0] : []), 0, 0, 0, 0];
    const bytes = encodeChunk(ranges, task.gzip);
    writeChunk(task.minmax[level], indices, bytes);
    state.written.bytes += bytes.length;
  });
  return state.written;
}

/** The reused codes of `level`'s run, `length` of them (its first run is the longest). */
function levelBuffer(state, level, length) {
  const { brick, channels, buffers } = state;
  buffers.levels[level] ??= new Uint8Array(channels * brick * brick * runBricks(level) * brick);
  return buffers.levels[level].subarray(0, length);
}

function runBricks(level) {
  return Math.max(1, RUN_BRICKS >> level);
}

function checkRawSizes({ fds, rawFiles, dimensions }) {
  const expected = dimensions[0] * dimensions[1] * dimensions[2] * 4;
  fds.forEach((fd, n) => {
    const size = fs.fstatSync(fd).size;
    if (size !== expected)
      throw new Error(`${rawFiles[n]}: ${size} bytes, not the ${expected} of its grid`);
  });
}

/** The run of `count` bricks from brick `first` ([x, y, z]) at `level`: built, written, returned. */
function buildRun(state, level, first, count) {
  const run =
    level === 0 ? readRun(state, first, count) : reduceChildren(state, level, first, count);
  writeRun(state, level, first, count, run);
  return run;
}

/** Level 0: the codes of the run's voxels, from the raw frame a row at a time or levelZero. */
function readRun(state, [bx, by, bz], count) {
  const { brick, channels } = state;
  const width = count * brick;
  const voxels = brick * brick * width;
  const full = brick * brick * RUN_BRICKS * brick;
  const components = state.levelZero ? (state.components ?? channels) : state.fds.length;
  const fields = Array.from({ length: components }, (_, c) => {
    state.buffers.fields[c] ??= new Float32Array(full);
    const field = state.buffers.fields[c].subarray(0, voxels).fill(NaN);
    if (state.levelZero) state.levelZero(field, c, [bx * brick, by * brick, bz * brick], width);
    else readRawRows(state, state.fds[c], field, [bx, by, bz], width);
    return field;
  });
  const codes = levelBuffer(state, 0, channels * voxels);
  state.buffers.mixed ??= channels === 3 ? new Uint8Array(3 * full) : null;
  const encoded =
    channels === 1
      ? encodeScalarField(fields[0], state.range, codes)
      : encodeVectorField(fields, state.range, state.buffers.mixed.subarray(0, 3 * voxels));
  // (the padding past the grid is NaN: missing, not counted as clamped)
  state.written.below += encoded.below;
  state.written.above += encoded.above;
  if (channels === 1) return { codes, width };
  // the vector's codes come interleaved (R, G, B per voxel): a run keeps each channel whole
  const mixed = encoded.codes;
  for (let n = 0; n < voxels; n++) {
    codes[n] = mixed[3 * n];
    codes[voxels + n] = mixed[3 * n + 1];
    codes[2 * voxels + n] = mixed[3 * n + 2];
  }
  return { codes, width };
}

/** One component of a level-0 run read from its raw file, a row of the run at a time. */
function readRawRows({ brick, dimensions }, fd, field, [bx, by, bz], width) {
  const [nx, ny, nz] = dimensions;
  const x0 = bx * brick;
  const columns = Math.min(width, nx - x0);
  const bytes = new Uint8Array(field.buffer);
  for (let k = 0; k < brick && bz * brick + k < nz; k++)
    for (let j = 0; j < brick && by * brick + j < ny; j++) {
      const at = ((bz * brick + k) * ny + by * brick + j) * nx + x0;
      readFully(fd, bytes, (k * brick + j) * width * 4, columns * 4, at * 4);
    }
}

/** A coarser level's run, from the finer runs that cover it. */
function reduceChildren(state, level, [bx, by, bz], count) {
  const { brick, channels, levels } = state;
  const width = count * brick;
  const run = { codes: levelBuffer(state, level, channels * brick * brick * width).fill(0), width };
  const finer = levels[level - 1];
  const [fbx, fby, fbz] = finer.bricks;
  const step = runBricks(level - 1);
  for (let cz = 2 * bz; cz < Math.min(2 * bz + 2, fbz); cz++)
    for (let cy = 2 * by; cy < Math.min(2 * by + 2, fby); cy++)
      for (let cx = 2 * bx; cx < Math.min(2 * (bx + count), fbx); cx += step) {
        const childCount = Math.min(step, fbx - cx);
        const child = buildRun(state, level - 1, [cx, cy, cz], childCount);
        reduceRun(child, run, {
          brick,
          channels,
          place: [
            ((cx - 2 * bx) * brick) / 2,
            ((cy - 2 * by) * brick) / 2,
            ((cz - 2 * bz) * brick) / 2,
          ],
          limits: [cx, cy, cz].map((b, axis) => finer.size[axis] - b * brick),
        });
      }
  return run;
}

/** Writes a run's bricks that hold any valid code, and notes every brick's min/max. */
function writeRun(state, level, [bx, by, bz], count, run) {
  const { brick, channels, t, levels } = state;
  const [nbx, nby, nbz] = levels[level].bricks;
  const ranges = state.ranges[level];
  for (let b = 0; b < count; b++) {
    state.buffers.brick ??= new Uint8Array(channels * brick ** 3);
    const { codes, ranges: brickRanges } = cutBrick(run, b, brick, channels, state.buffers.brick);
    brickRanges.forEach(([min, max], c) => {
      const at = 2 * (((c * nbz + bz) * nby + by) * nbx + bx + b);
      ranges[at] = min;
      ranges[at + 1] = max;
    });
    if (!codes) continue;
    const bytes = encodeChunk(codes, state.gzip);
    writeChunk(state.arrays[level], [t, ...(channels === 3 ? [0] : []), bz, by, bx + b], bytes);
    state.written.bricks++;
    state.written.bytes += bytes.length;
  }
}
