// The scale benchmark's procedural temperature (tools/bench/scaleBench.js): a plausible urban
// field on any grid, computed a row of voxels at a time so that no frame is ever held whole.
// The domain is 1000 m × 1000 m × 100 m whatever the grid (finer grids have finer voxels):
// air cooling with height over a ground warmed by the sun, warm air trapped in a 30 m wide street
// canyon along y at x = 500 m, a warm blob (a plume) crossing the domain and rising as t grows, a
// weak ripple, and building blocks as missing cubes (NaN, code 0) whose sides cross the 64³ brick
// borders of every size. Each term is separable, so a voxel costs a few multiplications.
import { encodeValue } from '../../src/shared/valueEncoding.js';

/** The benchmark's grids by the name --sizes takes. */
export const SCALE_SIZES = Object.freeze({
  250: [250, 250, 25],
  1000: [1000, 1000, 200],
  2048: [2048, 2048, 512],
});
/** The domain in metres (east, north, up). */
export const DOMAIN = [1000, 1000, 100];
/** The temperature's range in K: the codes span it. */
export const SCALE_RANGE = [290, 320];
/** Seconds between frames. */
export const FRAME_SECONDS = 300;
/** Frames of one crossing of the blob (it starts again after). */
const CROSSING = 12;
const STREET = { x: 500, halfWidth: 15 };
// block centres (m) along x and y, ±45 m: the street canyon lies between 440 and 560
const BLOCK_X = [130, 256, 440, 560, 744, 880];
const BLOCK_Y = [120, 256, 512, 744, 880];
const BLOCK_HALF = 45;

/** The grid of dataset.json for `dimensions`: spacing from the domain, origin at 0. */
export function scaleGrid(dimensions) {
  return {
    dimensions: [...dimensions],
    spacing: dimensions.map((n, axis) => DOMAIN[axis] / n),
    origin: [0, 0, 0],
  };
}

/** The building blocks: [x0, x1, y0, y1, height] in metres. */
export function scaleBlocks() {
  const blocks = [];
  BLOCK_X.forEach((x, i) =>
    BLOCK_Y.forEach((y, j) => {
      // heights 15–42 m, varied from block to block
      const height = 15 + 9 * ((i * 3 + j * 5) % 4);
      blocks.push([x - BLOCK_HALF, x + BLOCK_HALF, y - BLOCK_HALF, y + BLOCK_HALF, height]);
    }),
  );
  return blocks;
}

/** The index boxes of the blocks on a grid: voxels whose centre lies inside, [i0, i1) etc. */
function blockBoxes(spacing) {
  const first = (metres, axis) => Math.max(0, Math.ceil(metres / spacing[axis] - 0.5));
  return scaleBlocks().map(([x0, x1, y0, y1, height]) => ({
    i: [first(x0, 0), first(x1, 0)],
    j: [first(y0, 1), first(y1, 1)],
    k: first(height, 2),
  }));
}

/** Where the blob is at frame `t`: its centre in metres. */
export function blobCentre(t) {
  const s = (t % CROSSING) / (CROSSING - 1);
  return [150 + 700 * s, 250 + 450 * s, 15 + 35 * s];
}

/**
 * The field of frame `t` on `dimensions`: fillRow(out, offset, x0, count, j, k) writes the values
 * of voxels x0 … x0 + count - 1 of row (j, k) at out[offset …] (NaN inside a building).
 */
export function scaleField(dimensions, t) {
  const [dx, dy, dz] = scaleGrid(dimensions).spacing;
  const [nx] = dimensions;
  const [bx, by, bz] = blobCentre(t);
  const street = new Float64Array(nx);
  const blobX = new Float64Array(nx);
  const waveX = new Float64Array(nx);
  for (let i = 0; i < nx; i++) {
    const x = (i + 0.5) * dx;
    street[i] = 6 * Math.exp(-(((x - STREET.x) / STREET.halfWidth) ** 2));
    blobX[i] = Math.exp(-(((x - bx) / 70) ** 2));
    waveX[i] = Math.sin((2 * Math.PI * x) / 90 + 0.3 * t);
  }
  const boxes = blockBoxes([dx, dy, dz]);
  const fillRow = (out, offset, x0, count, j, k) => {
    const y = (j + 0.5) * dy;
    const z = (k + 0.5) * dz;
    // lapse rate, the sun-warmed ground and a slow warming through the day
    const base = 297 - 0.0065 * z + 4 * Math.exp(-z / 12) + 0.15 * t;
    const canyon = Math.exp(-z / 25);
    const blob = 9 * Math.exp(-(((y - by) / 70) ** 2) - ((z - bz) / 20) ** 2);
    const wave = 0.6 * Math.cos((2 * Math.PI * y) / 110);
    for (let n = 0, i = x0; n < count; n++, i++)
      out[offset + n] = base + street[i] * canyon + blob * blobX[i] + wave * waveX[i];
    for (const box of boxes) {
      if (k >= box.k || j < box.j[0] || j >= box.j[1]) continue;
      const from = Math.max(box.i[0], x0);
      const to = Math.min(box.i[1], x0 + count);
      for (let i = from; i < to; i++) out[offset + i - x0] = NaN;
    }
  };
  return { fillRow };
}

/**
 * The pyramid writer's levelZero for frame `t` (tools/store/pyramidWriter.js): fills a run of
 * `brick`³ bricks, width voxels along x, whose first voxel is [x0, y0, z0].
 */
export function scaleLevelZero(dimensions, t, brick) {
  const { fillRow } = scaleField(dimensions, t);
  const [nx, ny, nz] = dimensions;
  return (field, component, [x0, y0, z0], width) => {
    const columns = Math.min(width, nx - x0);
    for (let k = 0; k < brick && z0 + k < nz; k++)
      for (let j = 0; j < brick && y0 + j < ny; j++)
        fillRow(field, (k * brick + j) * width, x0, columns, y0 + j, z0 + k);
  };
}

/** Layers k0 … k1 - 1 of frame `t` whole (z, y, x), for a raw float32 frame of the PNG path. */
export function scaleLayers(dimensions, t, k0, k1, out) {
  const { fillRow } = scaleField(dimensions, t);
  const [nx, ny] = dimensions;
  for (let k = k0; k < k1; k++)
    for (let j = 0; j < ny; j++) fillRow(out, ((k - k0) * ny + j) * nx, 0, nx, j, k);
  return out;
}

/** code(i, j, k): the code of a voxel at frame `t`, as the store must hold it (for the tests). */
export function scaleCoder(dimensions, t) {
  const { fillRow } = scaleField(dimensions, t);
  // float32, as the pyramid writer holds a run's values before encoding them
  const value = new Float32Array(1);
  return (i, j, k) => {
    fillRow(value, 0, i, 1, j, k);
    return encodeValue(value[0], SCALE_RANGE);
  };
}
