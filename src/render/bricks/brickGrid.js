// The bricks of a volume's levels of detail (a Zarr store's OME-Zarr multiscales, level 0 the
// grid, each next level half of the one before, rounded up): brick b of level L holds that
// level's voxels [bB, (b + 1)B) along each axis, so it covers the grid's (level 0's) voxels
// [bB·2^L, (b + 1)B·2^L) and its children are bricks 2b and 2b + 1 of level L − 1 along each
// axis (an octree, the last children cut off at the grid's edge). Pure; axes x, y, z.

/**
 * @param {number[][]} dimensions [nx, ny, nz] of each level, finest first
 * @param {number} brick the bricks' edge in voxels (the store's chunks)
 */
export function brickGrid(dimensions, brick) {
  const levels = dimensions.map((size) => ({
    size,
    count: size.map((n) => Math.ceil(n / brick)),
  }));
  return { brick, levels, grid: dimensions[0], coarsest: levels.length - 1 };
}

/** A brick's key: level, then x, y, z (also the frame's, when a time is given). */
export function brickKey(level, [x, y, z], t = null) {
  return t === null ? `${level}/${x},${y},${z}` : `${t}/${level}/${x},${y},${z}`;
}

/** The bricks of the coarsest level (where every descent starts). */
export function rootBricks(grid) {
  const [cx, cy, cz] = grid.levels[grid.coarsest].count;
  const roots = [];
  for (let z = 0; z < cz; z++)
    for (let y = 0; y < cy; y++) for (let x = 0; x < cx; x++) roots.push([x, y, z]);
  return roots;
}

/** The children of brick b of `level` (bricks of level − 1), those inside the grid. */
export function childBricks(grid, level, b) {
  const count = grid.levels[level - 1].count;
  const children = [];
  for (let dz = 0; dz < 2; dz++)
    for (let dy = 0; dy < 2; dy++)
      for (let dx = 0; dx < 2; dx++) {
        const child = [2 * b[0] + dx, 2 * b[1] + dy, 2 * b[2] + dz];
        if (child.every((c, axis) => c < count[axis])) children.push(child);
      }
  return children;
}

/** The brick of `level` holding brick b of a finer level `from`. */
export function ancestorBrick(b, from, level) {
  const scale = 2 ** (level - from);
  return b.map((c) => Math.floor(c / scale));
}

/** The grid voxels (level 0) a brick covers: [low, high] corners, clipped to the grid. */
export function brickBounds(grid, level, b) {
  const span = grid.brick * 2 ** level;
  const low = b.map((c) => c * span);
  const high = b.map((c, axis) => Math.min((c + 1) * span, grid.grid[axis]));
  return [low, high];
}
