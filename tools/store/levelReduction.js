// One level of detail from the next finer one: each voxel of the coarser level is the 2×2×2 block
// of the finer voxels it covers. It holds the mean of the block's valid codes, rounded half up in
// whole numbers (floor((2 × sum + n) / 2n) for n valid codes), when at least half of the block's
// voxels inside the grid are valid, and stays missing (0) otherwise, so a mostly missing block
// (a building, the ground) stays missing and the codes of a coarser level are codes of the same
// range. A vector's components are averaged each, over the voxels where the vector is valid (not
// 0 in every component). python/canyon_zarr.py reduces in the same whole numbers.
//
// Codes travel in runs: `count` bricks side by side along x, as one block of
// channels × brick × brick × (count × brick) codes (channel, then z, y, x; x fastest).

/**
 * Reduces the finer run `child` into its place in the coarser run `parent`.
 * @param {{ codes: Uint8Array, width: number }} child @param {{ codes: Uint8Array, width: number }} parent
 * @param {object} where
 * @param {number} where.brick the brick edge (voxels) @param {number} where.channels
 * @param {number[]} where.place [x, y, z]: the parent voxel the child's first block reduces into
 * @param {number[]} where.limits [x, y, z]: how many of the child's voxels along each axis lie in
 *   the grid (from its first one; more than the run holds is fine)
 */
export function reduceRun(child, parent, { brick, channels, place, limits }) {
  const cw = child.width;
  const pw = parent.width;
  const childPlane = brick * cw;
  const childVolume = brick * childPlane;
  const parentVolume = brick * brick * pw;
  const valid = validity(child.codes, childVolume, channels);
  const [lx, ly, lz] = [
    Math.min(limits[0], cw),
    Math.min(limits[1], brick),
    Math.min(limits[2], brick),
  ];
  const sums = new Float64Array(channels);
  for (let z = 0; 2 * z < lz; z++) {
    const zb = Math.min(2 * z + 1, lz - 1);
    for (let y = 0; 2 * y < ly; y++) {
      const yb = Math.min(2 * y + 1, ly - 1);
      const out = ((place[2] + z) * brick + place[1] + y) * pw + place[0];
      for (let x = 0; 2 * x < lx; x++) {
        const xb = Math.min(2 * x + 1, lx - 1);
        const inGrid = (zb - 2 * z + 1) * (yb - 2 * y + 1) * (xb - 2 * x + 1);
        let n = 0;
        sums.fill(0);
        for (let k = 2 * z; k <= zb; k++)
          for (let j = 2 * y; j <= yb; j++)
            for (let i = 2 * x, index = k * childPlane + j * cw + i; i <= xb; i++, index++) {
              if (!valid[index]) continue;
              n++;
              for (let c = 0; c < channels; c++) sums[c] += child.codes[c * childVolume + index];
            }
        if (2 * n < inGrid) continue;
        for (let c = 0; c < channels; c++)
          parent.codes[c * parentVolume + out + x] = Math.floor((2 * sums[c] + n) / (2 * n));
      }
    }
  }
}

/** 1 where a voxel holds a value (not 0 in every channel), else 0. */
function validity(codes, volume, channels) {
  if (channels === 1) return codes;
  const valid = new Uint8Array(volume);
  for (let c = 0; c < channels; c++) {
    const offset = c * volume;
    for (let n = 0; n < volume; n++) if (codes[offset + n] !== 0) valid[n] = 1;
  }
  return valid;
}

/** The rule above in a line, for the store's attributes. */
export const REDUCTION =
  'each voxel of level L+1 is the 2×2×2 block of level L it covers: floor((2 × sum + n) / (2n)) ' +
  'of its n valid codes (per component for a vector, valid where not 0 in every component) when ' +
  '2n ≥ the block’s voxels inside the grid, else 0 (missing)';
