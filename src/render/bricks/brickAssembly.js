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
 * @returns {{ mask: Uint8Array, occluded: Uint8Array, size: number, complete: boolean }} the
 *   slot's (B + 2)³ voxels, and whether every neighbour the apron needed was there
 */
export function assembleSlot(grid, level, b, codesOf) {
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
  const neighbours = new Map();
  const neighbour = (dx, dy, dz) => {
    const key = dx + 3 * dy + 9 * dz;
    if (!neighbours.has(key)) neighbours.set(key, codesOf([b[0] + dx, b[1] + dy, b[2] + dz]));
    return neighbours.get(key);
  };
  const own = neighbour(0, 0, 0);
  const [X, Y, Z] = axes;
  const region = new Uint8Array(side ** 3);
  let complete = true;
  for (let z = 0; z < side; z++)
    for (let y = 0; y < side; y++)
      for (let x = 0, at = side * (y + side * z); x < side; x++, at++) {
        const codes = neighbour(X.offset[x], Y.offset[y], Z.offset[z]);
        if (codes) {
          region[at] = codes[X.inNeighbour[x] + B * (Y.inNeighbour[y] + B * Z.inNeighbour[z])];
          continue;
        }
        // a neighbour not loaded yet: the brick's own edge repeats
        const ring = (c) => c >= margin - 1 && c <= B + margin;
        if (ring(x) && ring(y) && ring(z)) complete = false;
        region[at] = own[X.inOwn[x] + B * (Y.inOwn[y] + B * Z.inOwn[z])];
      }
  return { ...slotLayouts(region, side, B + 2), complete };
}

/** The slot's two layouts from the region (a ring wider than the slot, for the fill). */
function slotLayouts(region, side, size) {
  const filled = fillMissing(region, [side, side, side]);
  const mask = new Uint8Array(size ** 3 * 2);
  const occluded = new Uint8Array(size ** 3);
  for (let z = 0; z < size; z++)
    for (let y = 0; y < size; y++)
      for (let x = 0; x < size; x++) {
        const from = x + 1 + side * (y + 1 + side * (z + 1));
        const to = x + size * (y + size * z);
        const code = region[from];
        mask[2 * to] = code;
        mask[2 * to + 1] = code === 0 ? 0 : 255;
        occluded[to] = filled[from];
      }
  return { mask, occluded, size };
}
