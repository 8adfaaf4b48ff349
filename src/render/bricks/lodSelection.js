// Which bricks a view needs, at which level of detail (src/render/bricks/brickGrid.js): from the
// coarsest level down, the brick whose voxels look largest on screen is split into its children
// first, until each brick in view has voxels of at most about `target` pixels (at its point
// nearest the eye), the finest level is reached, or the bricks would no longer fit the pool
// (`capacity`, counting the coarser bricks kept beneath as fallbacks). Bricks outside the view
// are left out; bricks that can show nothing (`empty`) are kept as leaves, never split nor
// loaded. Then what to load: coarse first, nearest first, so the first image comes at once and
// sharpens where the eye is. Pure: the camera is a model-to-clip matrix (column-major, as WebGL
// takes it) over the volume's box (centred on the origin, `boxSize` wide).
import { brickBounds, childBricks, rootBricks } from './brickGrid.js';

/**
 * @param {object} grid brickGrid()
 * @param {object} camera { modelToClip: number[16], boxSize: [x, y, z], viewport: [w, h],
 *   eye: [x, y, z] in model units, or null for an orthographic view }
 * @param {object} options { target: pixels a voxel may cover (1), capacity: most bricks,
 *   finest: the finest level to use (0), empty(level, b): whether a brick can show nothing }
 * @returns {{ leaves: object[], needed: object[], limited: boolean }} the bricks drawn
 *   ({ level, b, empty, pixels }), those to load, in order ({ level, b, distance }), and
 *   whether the capacity kept some coarser than the view needs
 */
export function selectBricks(grid, camera, options = {}) {
  const { target = 1, capacity = Infinity, finest = 0, empty = () => false } = options;
  const node = (level, b) => {
    const bounds = toModel(grid, camera.boxSize, brickBounds(grid, level, b));
    if (outsideView(camera.modelToClip, bounds)) return null;
    const near = nearestPoint(bounds, camera.eye);
    const isEmpty = empty(level, b);
    const pixels = isEmpty ? 0 : voxelPixels(grid, camera, level, near);
    return { level, b, empty: isEmpty, pixels, distance: distance(near, camera.eye) };
  };
  const kept = [];
  const open = new Heap((a, c) => a.pixels > c.pixels);
  let count = 0;
  let limited = false;
  const add = (entry) => {
    if (!entry) return;
    kept.push(entry);
    if (!entry.empty) count++;
    if (!entry.empty && entry.level > finest && entry.pixels > target) open.push(entry);
  };
  for (const b of rootBricks(grid)) add(node(grid.coarsest, b));
  while (open.size > 0) {
    const parent = open.pop();
    const children = childBricks(grid, parent.level, parent.b)
      .map((b) => node(parent.level - 1, b))
      .filter(Boolean);
    const added = children.filter((child) => !child.empty).length;
    if (count + added > capacity) {
      limited = true;
      continue;
    }
    parent.split = true;
    for (const child of children) add(child);
  }
  const leaves = kept.filter((entry) => !entry.split);
  const needed = kept
    .filter((entry) => !entry.empty)
    .sort((a, c) => c.level - a.level || a.distance - c.distance)
    .map(({ level, b, distance }) => ({ level, b, distance }));
  return { leaves, needed, limited };
}

/** A brick's bounds (grid voxels) in the box's model coordinates. */
function toModel(grid, boxSize, [low, high]) {
  const at = (v, axis) => (v / grid.grid[axis] - 0.5) * boxSize[axis];
  return [low.map(at), high.map(at)];
}

function project(m, [x, y, z]) {
  return [0, 1, 2, 3].map((i) => m[i] * x + m[4 + i] * y + m[8 + i] * z + m[12 + i]);
}

/** Whether a box lies wholly beyond one of the view's six clip planes. */
export function outsideView(m, [low, high]) {
  const corners = [];
  for (let n = 0; n < 8; n++)
    corners.push(
      project(
        m,
        [0, 1, 2].map((axis) => ((n >> axis) & 1 ? high : low)[axis]),
      ),
    );
  for (let axis = 0; axis < 3; axis++)
    for (const side of [-1, 1]) if (corners.every((c) => side * c[axis] > c[3])) return true;
  return false;
}

function nearestPoint([low, high], eye) {
  if (!eye) return low.map((l, axis) => 0.5 * (l + high[axis]));
  return eye.map((e, axis) => Math.min(Math.max(e, low[axis]), high[axis]));
}

function distance(point, eye) {
  return eye ? Math.hypot(...point.map((p, axis) => p - eye[axis])) : 0;
}

/** The pixels a voxel of `level` spans on screen at a point (the most along any axis). */
export function voxelPixels(grid, { modelToClip, boxSize, viewport }, level, point) {
  const centre = project(modelToClip, point);
  if (centre[3] <= 1e-9) return Infinity;
  let most = 0;
  for (let axis = 0; axis < 3; axis++) {
    const moved = [...point];
    moved[axis] += (2 ** level * boxSize[axis]) / grid.grid[axis];
    const other = project(modelToClip, moved);
    if (other[3] <= 1e-9) return Infinity;
    const dx = (other[0] / other[3] - centre[0] / centre[3]) * 0.5 * viewport[0];
    const dy = (other[1] / other[3] - centre[1] / centre[3]) * 0.5 * viewport[1];
    most = Math.max(most, Math.hypot(dx, dy));
  }
  return most;
}

/** A binary heap: pop() gives the entry `before` puts first. */
class Heap {
  constructor(before) {
    this.before = before;
    this.items = [];
  }
  get size() {
    return this.items.length;
  }
  push(item) {
    const items = this.items;
    items.push(item);
    for (let n = items.length - 1; n > 0;) {
      const up = (n - 1) >> 1;
      if (!this.before(items[n], items[up])) break;
      [items[n], items[up]] = [items[up], items[n]];
      n = up;
    }
  }
  pop() {
    const items = this.items;
    const top = items[0];
    const last = items.pop();
    if (items.length > 0) {
      items[0] = last;
      for (let n = 0; ;) {
        const [a, c] = [2 * n + 1, 2 * n + 2];
        let best = n;
        if (a < items.length && this.before(items[a], items[best])) best = a;
        if (c < items.length && this.before(items[c], items[best])) best = c;
        if (best === n) break;
        [items[n], items[best]] = [items[best], items[n]];
        n = best;
      }
    }
    return top;
  }
}
