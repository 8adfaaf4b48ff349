// What each brick of a frame can show, for bricks that need not be loaded: the store's per-brick
// [min, max] of valid codes (`<variable>_minmax`, [0, 0] when all missing), widened over the
// bricks' descendants (a coarse brick's mean may hide a fine brick's extreme) and over their 26
// neighbours (trilinear samples within half a voxel of a face read the neighbour). Pure.

/**
 * @param {object} grid brickGrid()
 * @param {Uint8Array[]} minmax each level's (bz, by, bx, 2) array for the frame
 * @returns {{ low: Uint8Array, high: Uint8Array }[]} per level, x fastest; low > high: none
 */
export function brickRanges(grid, minmax) {
  const own = grid.levels.map(({ count: [cx, cy, cz] }, level) => {
    const low = new Uint8Array(cx * cy * cz).fill(255);
    const high = new Uint8Array(cx * cy * cz);
    const values = minmax[level];
    for (let n = 0; n < low.length; n++) {
      const [a, b] = [values[2 * n], values[2 * n + 1]];
      if (a === 0 && b === 0) continue;
      low[n] = a;
      high[n] = b;
    }
    return { low, high };
  });
  // each brick takes its children's ranges, finest first
  for (let level = 1; level < grid.levels.length; level++) {
    const [cx, cy] = grid.levels[level].count;
    const [fx, fy, fz] = grid.levels[level - 1].count;
    const fine = own[level - 1];
    const coarse = own[level];
    for (let z = 0; z < fz; z++)
      for (let y = 0; y < fy; y++)
        for (let x = 0; x < fx; x++) {
          const from = x + fx * (y + fy * z);
          const to = (x >> 1) + cx * ((y >> 1) + cy * (z >> 1));
          coarse.low[to] = Math.min(coarse.low[to], fine.low[from]);
          coarse.high[to] = Math.max(coarse.high[to], fine.high[from]);
        }
  }
  return own.map((range, level) => dilate(range, grid.levels[level].count));
}

function dilate({ low, high }, [cx, cy, cz]) {
  const out = { low: Uint8Array.from(low), high: Uint8Array.from(high) };
  for (let z = 0; z < cz; z++)
    for (let y = 0; y < cy; y++)
      for (let x = 0; x < cx; x++) {
        const at = x + cx * (y + cy * z);
        for (let c = Math.max(z - 1, 0); c <= Math.min(z + 1, cz - 1); c++)
          for (let b = Math.max(y - 1, 0); b <= Math.min(y + 1, cy - 1); b++)
            for (let a = Math.max(x - 1, 0); a <= Math.min(x + 1, cx - 1); a++) {
              const from = a + cx * (b + cy * c);
              out.low[at] = Math.min(out.low[at], low[from]);
              out.high[at] = Math.max(out.high[at], high[from]);
            }
      }
  return out;
}

/**
 * Whether a brick can show nothing: none of its codes in `visible` ([low, high] of the
 * normalised codes the transfer function shows, null for none; [0, 1] shows every valid code).
 */
export function emptyBrick(ranges, grid, level, [x, y, z], visible) {
  const [cx, cy] = grid.levels[level].count;
  const at = x + cx * (y + cy * z);
  const { low, high } = ranges[level];
  if (low[at] > high[at]) return true;
  if (!visible) return true;
  return high[at] < visible[0] * 255 || low[at] > visible[1] * 255;
}
