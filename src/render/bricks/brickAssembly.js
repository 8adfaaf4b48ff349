// The voxels of one slot of the brick pool: a brick's codes with a one-voxel apron from its
// neighbours of the same level, so that trilinear samples across a brick's faces read what a
// whole-volume texture would (and missing voxels never bleed across a border). Where the grid
// ends the edge voxels repeat (a texture's clamp to edge); where a neighbour has not been
// loaded the brick's own edge repeats until it comes (then the slot is made again). Two
// layouts, as the whole-volume textures (src/render/volumeTextures.js): `mask`, code and
// validity (RG), and `occluded`, the codes with missing voxels beside valid ones filled
// (src/shared/missingFill.js, over a second ring of neighbours so the apron is filled as the
// whole grid's would be). Pure.
import { fillMissing } from '../../shared/missingFill.js';

/**
 * @param {object} grid brickGrid() @param {number} level @param {number[]} b the brick
 * @param {(b: number[]) => Uint8Array | null} codesOf a brick's codes at this level (B³, x
 *   fastest, as the store's chunk), or null when it has not been loaded
 * @param {boolean} filled whether to make the `occluded` layout too
 * @returns {{ mask: Uint8Array, occluded: Uint8Array, size: number, complete: boolean }} the
 *   slot's (B + 2)³ voxels, and whether every neighbour the apron needed was there
 */
export function assembleSlot(grid, level, b, codesOf, filled = true) {
  const B = grid.brick;
  const dims = grid.levels[level].size;
  const margin = 2;
  const side = B + 2 * margin;
  // per axis and region coordinate: the neighbour (-1, 0, 1) holding the level's voxel it
  // repeats (clamped to the grid), the index in that neighbour, and the nearest in the brick
  const axes = [0, 1, 2].map((axis) => {
    const own = Math.min(B, dims[axis] - b[axis] * B);
    const offset = new Int8Array(side);
    const inNeighbour = new Int32Array(side);
    const inOwn = new Int32Array(side);
    for (let c = 0; c < side; c++) {
      const v = Math.min(Math.max(b[axis] * B - margin + c, 0), dims[axis] - 1);
      offset[c] = Math.floor(v / B) - b[axis];
      inNeighbour[c] = v - Math.floor(v / B) * B;
      inOwn[c] = Math.min(Math.max(v - b[axis] * B, 0), own - 1);
    }
    return { offset, inNeighbour, inOwn };
  });
  // the 27 bricks about it (index dx + 3 dy + 9 dz, each offset + 1), asked for once
  const neighbours = new Array(27);
  const neighbour = (dx, dy, dz) => {
    const n = dx + 1 + 3 * (dy + 1) + 9 * (dz + 1);
    if (neighbours[n] === undefined)
      neighbours[n] = codesOf([b[0] + dx, b[1] + dy, b[2] + dz]) ?? null;
    return neighbours[n];
  };
  const own = neighbour(0, 0, 0);
  const [X, Y, Z] = axes;
  const region = new Uint8Array(side ** 3);
  const ring = (c) => c >= margin - 1 && c <= B + margin;
  let complete = true;
  for (let z = 0; z < side; z++)
    for (let y = 0; y < side; y++) {
      const rows = [-1, 0, 1].map((dx) => neighbour(dx, Y.offset[y], Z.offset[z]));
      const base = B * (Y.inNeighbour[y] + B * Z.inNeighbour[z]);
      const ownBase = B * (Y.inOwn[y] + B * Z.inOwn[z]);
      for (let x = 0, at = side * (y + side * z); x < side; x++, at++) {
        const codes = rows[X.offset[x] + 1];
        if (codes) region[at] = codes[X.inNeighbour[x] + base];
        else {
          // a neighbour not loaded yet: the brick's own edge repeats
          region[at] = own[X.inOwn[x] + ownBase];
          if (ring(x) && ring(y) && ring(z)) complete = false;
        }
      }
    }
  return { ...slotLayouts(region, side, B + 2, filled), complete };
}

/**
 * The slot's layouts from the region (a ring wider than the slot, for the fill); `occluded` is
 * null unless `fill` (no pool of filled codes asked for: the fill is the slow part).
 */
function slotLayouts(region, side, size, fill) {
  const filled = fill ? fillMissing(region, [side, side, side]) : region;
  const mask = new Uint8Array(size ** 3 * 2);
  const occluded = fill ? new Uint8Array(size ** 3) : null;
  for (let z = 0; z < size; z++)
    for (let y = 0; y < size; y++)
      for (let x = 0; x < size; x++) {
        const from = x + 1 + side * (y + 1 + side * (z + 1));
        const to = x + size * (y + size * z);
        const code = region[from];
        mask[2 * to] = code;
        mask[2 * to + 1] = code === 0 ? 0 : 255;
        if (occluded) occluded[to] = filled[from];
      }
  return { mask, occluded, size };
}
