// Buildings from a dataset's own missing-value mask, for data with no footprints (the seed
// paper's Madrid slices): columns of missing voxels standing on the ground become blocks. Equal
// heights are merged into rectangles for the roofs, and walls are only made where the height
// changes, merged along runs, so the mesh is compact (not one box per voxel). Coordinates are in
// the grid's own frame (metres from its origin).
import { readDatasetJson, readFrameCodes } from '../io/datasetReader.js';
import { Worker } from 'node:worker_threads';
import { InputError } from '../support/InputError.js';
import { levelFaces } from '../../src/shared/levels.js';

export const name = 'mask';
export const describes = '"mask" (blocks from the volume\'s missing cells)';

/** The word "mask", not a file. */
export function detect(file) {
  return file === 'mask';
}

/** Column heights (in voxels) of missing voxels standing on the ground, voxel order i + nx * j. */
export function columnHeights(codes, dimensions, channels = 1) {
  const [nx, ny, nz] = dimensions;
  const heights = new Uint16Array(nx * ny);
  let floating = 0;
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      let k = 0;
      const missing = (level) => {
        const p = (i + nx * (j + ny * level)) * channels;
        for (let c = 0; c < channels; c++) if (codes[p + c] !== 0) return false;
        return true;
      };
      while (k < nz && missing(k)) k++;
      heights[i + nx * j] = k;
      for (let above = k + 1; above < nz; above++) if (missing(above)) floating++;
    }
  }
  return { heights, floating };
}

/**
 * Blocks from a height map: one building per 4-connected group of columns, roofs as maximal
 * rectangles of equal height, walls where the height drops, merged along each run.
 * @returns {{ id: string, height: number, surfaces: { semantic: string, rings: number[][][] }[] }[]}
 */
export function blocksFromHeights(heights, nx, ny, spacing) {
  const { label, blocks } = labelBlocks(heights, nx, ny, spacing[2]);
  addRoofs(blocks, label, heights, nx, ny, spacing);
  addWalls(blocks, label, heights, nx, ny, spacing);
  return blocks.map(({ id, height, surfaces }) => ({ id, height, surfaces, oriented: true }));
}

/**
 * The 4-connected groups of columns with a height, as blocks with no surfaces yet; `label`
 * holds each column's block (-1 for none).
 */
function labelBlocks(heights, nx, ny, dz) {
  const label = new Int32Array(nx * ny).fill(-1);
  const blocks = [];
  for (let start = 0; start < nx * ny; start++) {
    if (heights[start] === 0 || label[start] >= 0) continue;
    const id = blocks.length;
    const queue = [start];
    label[start] = id;
    let top = 0;
    const cells = [];
    while (queue.length > 0) {
      const cell = queue.pop();
      cells.push(cell);
      top = Math.max(top, heights[cell]);
      const i = cell % nx;
      const j = (cell - i) / nx;
      for (const [a, b] of [
        [i + 1, j],
        [i - 1, j],
        [i, j + 1],
        [i, j - 1],
      ]) {
        if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
        const next = a + nx * b;
        if (heights[next] > 0 && label[next] < 0) {
          label[next] = id;
          queue.push(next);
        }
      }
    }
    blocks.push({ id: `block-${id + 1}`, height: top * dz, cells, surfaces: [] });
  }
  return { label, blocks };
}

/** Roofs: greedy rectangles of equal height inside one block, row by row from the south-west. */
function addRoofs(blocks, label, heights, nx, ny, [dx, dy, dz]) {
  const used = new Uint8Array(nx * ny);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const cell = i + nx * j;
      const h = heights[cell];
      if (h === 0 || used[cell]) continue;
      let i1 = i;
      while (i1 + 1 < nx && heights[i1 + 1 + nx * j] === h && !used[i1 + 1 + nx * j]) i1++;
      let j1 = j;
      grow: while (j1 + 1 < ny) {
        for (let a = i; a <= i1; a++)
          if (heights[a + nx * (j1 + 1)] !== h || used[a + nx * (j1 + 1)]) break grow;
        j1++;
      }
      for (let b = j; b <= j1; b++) for (let a = i; a <= i1; a++) used[a + nx * b] = 1;
      const z = h * dz;
      blocks[label[cell]].surfaces.push({
        semantic: 'roof',
        rings: [
          [
            [i * dx, j * dy, z],
            [(i1 + 1) * dx, j * dy, z],
            [(i1 + 1) * dx, (j1 + 1) * dy, z],
            [i * dx, (j1 + 1) * dy, z],
          ],
        ],
      });
    }
  }
}

/**
 * Walls across each cell edge where the height drops, merged along the edge's line: faces
 * looking east (+x) and west (-x) on lines x = const with runs along j, then north (+y) and
 * south (-y) on lines y = const with runs along i.
 */
function addWalls(blocks, label, heights, nx, ny, [dx, dy, dz]) {
  const at = (i, j) => (i < 0 || j < 0 || i >= nx || j >= ny ? 0 : heights[i + nx * j]);
  for (const axis of [0, 1]) {
    const [lines, length, across, along] = axis === 0 ? [nx, ny, dx, dy] : [ny, nx, dy, dx];
    // (line, n): the n-th cell of a line, as (i, j); a point (on the line, along it) as (x, y)
    const cell = axis === 0 ? (line, n) => [line, n] : (line, n) => [n, line];
    const point = axis === 0 ? (a, b) => [a, b] : (a, b) => [b, a];
    for (const side of [1, -1]) {
      // outward: seen from outside, an east wall runs south to north, a north wall east to west
      const forward = (axis === 0) === side > 0;
      for (let line = 0; line < lines; line++) {
        // the wall's line: the cells' far face (side 1) or near face (side -1)
        const face = (side > 0 ? line + 1 : line) * across;
        const drop = (n) => {
          const [i, j] = cell(line, n);
          const [ni, nj] = axis === 0 ? [i + side, j] : [i, j + side];
          return [at(i, j), at(ni, nj), label[i + nx * j]];
        };
        eachDrop(length, drop, (run) => {
          const a = point(face, run.start * along);
          const b = point(face, (run.end + 1) * along);
          const [from, to] = forward ? [a, b] : [b, a];
          blocks[run.block].surfaces.push(wallSurface(from, to, run.low * dz, run.high * dz));
        });
      }
    }
  }
}

/**
 * The runs of one line of cells whose height drops to the neighbour's across the line: cells in
 * a row of one block with the same height and the same neighbour's height make one run
 * { block, low, high, start, end }, handed to `emit`. `drop(n)` gives cell n's [height,
 * neighbour's height, block].
 */
function eachDrop(length, drop, emit) {
  let run = null;
  for (let n = 0; n < length; n++) {
    const [high, low, block] = drop(n);
    if (high > low) {
      if (run && run.block === block && run.low === low && run.high === high && run.end === n - 1)
        run.end = n;
      else {
        if (run) emit(run);
        run = { block, low, high, start: n, end: n };
      }
    } else if (run) {
      emit(run);
      run = null;
    }
  }
  if (run) emit(run);
}

/** A wall from the line a-b (x, y) at height low up to high, wound from a to b. */
function wallSurface([ax, ay], [bx, by], low, high) {
  return {
    semantic: 'wall',
    rings: [
      [
        [ax, ay, low],
        [bx, by, low],
        [bx, by, high],
        [ax, ay, high],
      ],
    ],
  };
}

/**
 * What the mask source is made of, read and computed from a dataset folder: the first
 * variable's frame 0, its column heights and the blocks (run in a worker by open).
 */
export function maskBlocks(folder) {
  const dataset = readDatasetJson(folder);
  const [name, variable] = Object.entries(dataset.variables ?? {})[0] ?? [];
  if (!name)
    throw new InputError(
      `${folder}: --buildings mask needs a volume in the dataset; convert one with --var first (or together)`,
    );
  const codes = readFrameCodes(folder, dataset, name, 0);
  const { heights, floating } = columnHeights(
    codes,
    dataset.grid.dimensions,
    variable.kind === 'vector' ? 3 : 1,
  );
  const [nx, ny] = dataset.grid.dimensions;
  // uneven layers: roofs at the layers' top faces, in metres
  const { levels, spacing } = dataset.grid;
  const faces = Array.isArray(levels) ? levelFaces(levels) : null;
  const blocks = faces
    ? blocksFromHeights(
        Float64Array.from(heights, (layers) => faces[layers]),
        nx,
        ny,
        [spacing[0], spacing[1], 1],
      )
    : blocksFromHeights(heights, nx, ny, spacing);
  return { name, crs: dataset.grid.crs, nx, ny, heights, floating, blocks };
}

/**
 * The mask source for `--buildings mask` on the dataset folder. The frame is decoded and the
 * blocks made in a worker thread, so that Ctrl-C and SIGTERM act meanwhile on a large grid.
 */
export async function open(_file, { datasetFolder }) {
  if (!datasetFolder)
    throw new InputError(
      '--buildings mask: needs a dataset (with --var, or an existing --out folder)',
    );
  const { name, crs, nx, ny, heights, floating, blocks } = await inWorker(datasetFolder);
  const skipped =
    floating > 0
      ? { [`missing voxels not standing on the ground (not taken as buildings)`]: floating }
      : {};
  return {
    format: `mask of ${name}`,
    crs,
    gridFrame: true,
    extent: null,
    skipped,
    choice: `blocks from the missing voxels of ${name} (frame 0) standing on the ground`,
    /** Marks the cells the blocks fill (voxel order i + nx·(j + ny·k)) in `cells`. */
    markHidden(cells) {
      for (let column = 0; column < nx * ny; column++)
        for (let k = 0; k < heights[column]; k++) cells[column + nx * ny * k] = 1;
    },
    async *buildings() {
      yield* blocks;
    },
  };
}

function inWorker(folder) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(new URL('./maskWorker.js', import.meta.url), { workerData: folder });
    worker.once('message', ({ result, error }) => {
      worker.terminate();
      if (!error) resolve(result);
      else if (error.name === 'InputError') reject(new InputError(error.message));
      else reject(Object.assign(new Error(error.message), { stack: error.stack }));
    });
    worker.once('error', reject);
  });
}
