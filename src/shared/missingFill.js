// Missing voxels (code 0) filled from their valid neighbours, for volumes whose missing voxels
// the scene's opaque geometry hides (buildings made from the mask): a ray never goes inside
// them, but trilinear samples beside a wall read the first layer of missing voxels, which must
// then hold the neighbouring air's codes, not 0, so nothing bleeds. Deeper missing voxels stay 0.
// Pure; codes in voxel order i + nx·(j + ny·k).

/**
 * @param {Uint8Array} codes one code a voxel, 0 = missing
 * @param {number[]} dimensions [nx, ny, nz]
 * @returns {Uint8Array} the codes, each missing voxel with a valid voxel among its 26
 *   neighbours set to their rounded mean
 */
export function fillMissing(codes, [nx, ny, nz]) {
  const filled = Uint8Array.from(codes);
  for (let k = 0; k < nz; k++) {
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const voxel = i + nx * (j + ny * k);
        if (codes[voxel] !== 0) continue;
        let sum = 0;
        let count = 0;
        for (let c = Math.max(k - 1, 0); c <= Math.min(k + 1, nz - 1); c++) {
          for (let b = Math.max(j - 1, 0); b <= Math.min(j + 1, ny - 1); b++) {
            for (let a = Math.max(i - 1, 0); a <= Math.min(i + 1, nx - 1); a++) {
              const code = codes[a + nx * (b + ny * c)];
              if (code !== 0) {
                sum += code;
                count++;
              }
            }
          }
        }
        if (count > 0) filled[voxel] = Math.round(sum / count);
      }
    }
  }
  return filled;
}
