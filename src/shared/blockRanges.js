// The range of codes in each block of a volume, for empty-space skipping: blocks of `size`³
// voxels, each [min, max] of the codes > 0 within it and one voxel around it (what trilinear
// samples inside the block can reach); a block with none is [255, 0], empty whatever is shown.

/**
 * @param {Uint8Array} codes i + nx (j + ny k), 0 missing
 * @param {number[]} dimensions [nx, ny, nz]
 * @returns {{ ranges: Uint8Array, count: number[] }} ranges: [min, max] per block, bx fastest
 */
export function blockRanges(codes, [nx, ny, nz], size = 8) {
  const count = [nx, ny, nz].map((n) => Math.ceil(n / size));
  const [bx, by, bz] = count;
  const ranges = new Uint8Array(bx * by * bz * 2);
  for (let b = 0; b < ranges.length; b += 2) ranges.set([255, 0], b);
  // each voxel widens its own block and, on a block's edge, the neighbour that reaches it
  const reach = (index, blocks) => {
    const own = Math.floor(index / size);
    const within = index - own * size;
    const low = within === 0 && own > 0 ? own - 1 : own;
    const high = within === size - 1 && own < blocks - 1 ? own + 1 : own;
    return [low, high];
  };
  for (let k = 0; k < nz; k++) {
    const [k0, k1] = reach(k, bz);
    for (let j = 0; j < ny; j++) {
      const [j0, j1] = reach(j, by);
      for (let i = 0; i < nx; i++) {
        const code = codes[i + nx * (j + ny * k)];
        if (code === 0) continue;
        const [i0, i1] = reach(i, bx);
        for (let c = k0; c <= k1; c++)
          for (let b = j0; b <= j1; b++)
            for (let a = i0; a <= i1; a++) {
              const at = 2 * (a + bx * (b + by * c));
              if (code < ranges[at]) ranges[at] = code;
              if (code > ranges[at + 1]) ranges[at + 1] = code;
            }
      }
    }
  }
  return { ranges, count };
}
