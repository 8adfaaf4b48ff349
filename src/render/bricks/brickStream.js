// A variable of a Canyon Zarr store streamed as bricks (issue 12): for each frame drawn, the
// bricks the view needs at the level of detail it needs (lodSelection.js), fetched six at a
// time by priority (the frame shown, then the one it blends into, then the next ones: coarse
// first, nearest first), decoded into a cache of codes, put into the GPU pool with their
// aprons (brickAssembly.js, brickPool.js) a few each frame, and found through each frame's
// indirection table (brickTable.js). Bricks that can show nothing under the transfer function
// are never loaded (brickRanges.js). Nothing waits: a brick not there yet is drawn from a
// coarser one. Only stores whose arrays are uint8 codes in cubic bricks (the converter's)
// stream; others are read whole (zarrTextures.js).
import { zarrLevels } from '../../shared/zarr/zarrFrames.js';
import { openZarrArray } from '../../shared/zarr/zarrArray.js';
import { brickGrid, brickKey } from './brickGrid.js';
import { selectBricks } from './lodSelection.js';
import { brickTable } from './brickTable.js';
import { assembleSlot } from './brickAssembly.js';
import { BrickPool, DEFAULT_BUDGET } from './brickPool.js';
import { brickRanges, emptyBrick } from './brickRanges.js';

const IN_FLIGHT = 6;
// decoded bricks kept in the page (the apron of a later neighbour, a frame shown again)
const CACHE_BYTES = 160 * 2 ** 20;
// milliseconds of putting bricks on the GPU before the page may draw and handle input again
const UPLOAD_MS = 30;
// frames a pool holds bricks of at once: the one shown and the one it blends into, and spare
const POOL_FRAMES = 4;

/**
 * A stream for the store's variable, or null when its arrays are not brick-chunked codes with
 * brick ranges (the reader then loads whole levels).
 */
export async function openBrickStream(store, variable) {
  const levels = await zarrLevels(store, variable);
  const brick = levels[0].array.chunks.at(-1);
  const brickable = levels.every(
    ({ array }) =>
      array.Type === Uint8Array &&
      array.shape.length === 4 &&
      array.chunks.join() === [1, brick, brick, brick].join(),
  );
  if (!brickable) return null;
  let minmax;
  try {
    minmax = await Promise.all(levels.map(({ path }) => openZarrArray(`${store}/${path}_minmax`)));
  } catch {
    return null;
  }
  return new BrickStream(
    levels.map(({ array }) => array),
    minmax,
    brickGrid(
      levels.map(({ dimensions }) => dimensions),
      brick,
    ),
  );
}

export class BrickStream {
  constructor(arrays, minmax, grid) {
    this.arrays = arrays;
    this.minmax = minmax;
    this.grid = grid;
    this.ranges = new Map();
    this.cache = new Map();
    this.inFlight = new Map();
    this.queue = [];
    this.stale = new Set();
    this.incomplete = new Set();
    this.tables = new Map();
    this.selections = new Map();
    this.onChange = () => {};
    this.pool = null;
    this.unshown = 0;
    this.lastDraw = -Infinity;
    this.drawInterval = 0;
    this.drawnOnce = false;
  }

  /** The frame's brick ranges, or null while they load (then onChange is called). */
  frameRanges(t) {
    const kept = this.ranges.get(t);
    if (kept) return kept.ready ?? null;
    const entry = { ready: null };
    this.ranges.set(t, entry);
    // the converter writes every frame's ranges: one not there is a store cut short, said (a
    // volume drawn as if all its bricks were missing would be blank without a word), and not
    // asked for again each draw
    Promise.all(this.minmax.map((array) => array.chunk([t, 0, 0, 0, 0], { required: true })))
      .then((values) => {
        entry.ready = brickRanges(this.grid, values);
        this.onChange();
      })
      .catch((error) => this.onChange(error));
    if (this.ranges.size > 32) this.ranges.delete(this.ranges.keys().next().value);
    return null;
  }

  /**
   * Prepares the frames of one draw: `frames` the times drawn (the shown one, then the one it
   * blends into), `prefetch` those that follow. Returns per drawn frame its table texture and
   * what it holds, or null while any drawn frame has nothing to draw yet.
   */
  draw(gl, { frames, prefetch, camera, visible, kind, budget = DEFAULT_BUDGET }) {
    if (this.pool?.budget !== budget) {
      // a new budget: a new pool (its bricks put in again)
      this.pool?.delete();
      this.pool = new BrickPool(gl, this.grid.brick, this.wantedSlots(), budget);
    }
    this.pool.texture(kind);
    const capacity = Math.floor((0.9 * this.pool.capacity) / frames.length);
    const chosen = [];
    for (const t of frames) {
      const ranges = this.frameRanges(t);
      chosen.push(ranges && this.select(t, ranges, camera, visible, capacity));
    }
    const kept = new Set();
    for (const [n, selection] of chosen.entries())
      for (const { level, b } of selection?.needed ?? []) kept.add(brickKey(level, b, frames[n]));
    this.noteDraw();
    this.wanted = { chosen, frames, kept };
    this.scheduleUploads();
    this.request(chosen, frames, prefetch);
    if (chosen.some((selection) => !selection)) return null;
    const views = chosen.map((selection, n) => this.view(gl, frames[n], selection));
    // a brick drawn with its neighbour's face still missing from its apron is not finished
    const refreshing = [...this.stale].some((key) => kept.has(key));
    for (const view of views) view.bricks.complete &&= !refreshing;
    if (views.some((view) => view.levels === null)) return null;
    this.drawnOnce = true;
    return views;
  }

  /** The most slots this variable could use: every brick of every level, for a few frames. */
  wantedSlots() {
    const bricks = this.grid.levels.reduce(
      (sum, { count }) => sum + count[0] * count[1] * count[2],
      0,
    );
    return bricks * POOL_FRAMES;
  }

  select(t, ranges, camera, visible, capacity) {
    const key = `${camera.key}|${visible}|${capacity}`;
    const kept = this.selections.get(t);
    if (kept?.key === key) return kept.selection;
    const selection = selectBricks(this.grid, camera, {
      capacity,
      empty: (level, b) => emptyBrick(ranges, this.grid, level, b, visible),
    });
    this.selections.set(t, { key, selection });
    if (this.selections.size > 8) this.selections.delete(this.selections.keys().next().value);
    return selection;
  }

  /**
   * Puts the decoded bricks the frames last drawn need into the pool, in their order, a few
   * milliseconds at a time between draws (a slow GPU's draws would hold them back), then asks
   * for a draw.
   */
  scheduleUploads() {
    if (this.uploading) return;
    this.uploading = setTimeout(() => {
      this.uploading = null;
      if (!this.wanted || !this.pool?.textures.mask) return;
      const { put, more } = this.upload(this.wanted);
      this.unshown += put;
      if (more) this.scheduleUploads();
      // a draw once nothing is left to put in, or when the last one is a while ago: on a slow
      // GPU a draw after every few bricks would take most of the time refinement has
      const due = performance.now() - this.lastDraw > Math.max(500, 3 * this.drawInterval);
      if (this.unshown > 0 && (!more || due || !this.drawnOnce)) {
        this.unshown = 0;
        this.onChange();
      }
    }, 0);
  }

  /** Notes a draw's time: the interval between draws (a slow GPU's) paces the redraws asked for. */
  noteDraw() {
    const now = performance.now();
    const since = now - this.lastDraw;
    if (since < 10000) this.drawInterval = 0.7 * this.drawInterval + 0.3 * since;
    this.lastDraw = now;
  }

  upload({ chosen, frames, kept }) {
    const start = performance.now();
    let put = 0;
    for (const [n, selection] of chosen.entries())
      for (const { level, b } of selection?.needed ?? []) {
        const key = brickKey(level, b, frames[n]);
        if (!this.cache.has(key) || (this.pool.has(key) && !this.stale.has(key))) continue;
        if (performance.now() - start > UPLOAD_MS) return { put, more: true };
        const codesOf = (nb) => this.cache.get(brickKey(level, nb, frames[n])) ?? null;
        const filled = Boolean(this.pool.textures.occluded);
        const voxels = assembleSlot(this.grid, level, b, codesOf, filled);
        if (!this.pool.put(key, voxels, kept)) return { put, more: false };
        put++;
        this.stale.delete(key);
        if (voxels.complete) this.incomplete.delete(key);
        else this.incomplete.add(key);
      }
    return { put, more: false };
  }

  /** Asks for the bricks not yet decoded: the drawn frames' in order, then the prefetched. */
  request(chosen, frames, prefetch) {
    const queue = [];
    for (const [n, selection] of chosen.entries())
      for (const { level, b } of selection?.needed ?? []) queue.push({ t: frames[n], level, b });
    // the frames that follow: their brick ranges, and the bricks the shown frame needs, decoded
    // ahead of time
    for (const t of prefetch) {
      this.frameRanges(t);
      for (const { level, b } of chosen[0]?.needed ?? []) queue.push({ t, level, b });
    }
    this.queue = queue.filter(({ t, level, b }) => {
      const key = brickKey(level, b, t);
      return !this.cache.has(key) && !this.inFlight.has(key);
    });
    this.pump();
  }

  pump() {
    while (this.inFlight.size < IN_FLIGHT && this.queue.length > 0) {
      const { t, level, b } = this.queue.shift();
      const key = brickKey(level, b, t);
      if (this.cache.has(key) || this.inFlight.has(key)) continue;
      const loading = this.arrays[level]
        .chunk([t, b[2], b[1], b[0]])
        .then((codes) => this.arrived(key, level, b, t, codes))
        .catch((error) => this.onChange(error))
        .finally(() => {
          this.inFlight.delete(key);
          this.pump();
        });
      this.inFlight.set(key, loading);
    }
  }

  arrived(key, level, b, t, codes) {
    this.cache.set(key, codes);
    while (this.cache.size * codes.length > CACHE_BYTES)
      this.cache.delete(this.cache.keys().next().value);
    // the neighbours drawn with this brick's edge in place of its voxels are made again
    for (let dz = -1; dz <= 1; dz++)
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) {
          const neighbour = brickKey(level, [b[0] + dx, b[1] + dy, b[2] + dz], t);
          if (this.incomplete.has(neighbour)) this.stale.add(neighbour);
        }
    this.scheduleUploads();
  }

  /** The frame's indirection table on the GPU and what it draws. */
  view(gl, t, selection) {
    const { table, drawn, waiting, levels } = brickTable(this.grid, selection.leaves, (level, b) =>
      this.pool.slotOf(brickKey(level, b, t)),
    );
    let texture = this.tables.get(t);
    const count = this.grid.levels[0].count;
    if (!texture) {
      texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_3D, texture);
      gl.texStorage3D(gl.TEXTURE_3D, 1, gl.RGBA8UI, ...count);
      for (const filter of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER])
        gl.texParameteri(gl.TEXTURE_3D, filter, gl.NEAREST);
      this.tables.set(t, texture);
      if (this.tables.size > 8) {
        const [old, oldTexture] = this.tables.entries().next().value;
        gl.deleteTexture(oldTexture);
        this.tables.delete(old);
      }
    }
    gl.bindTexture(gl.TEXTURE_3D, texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texSubImage3D(gl.TEXTURE_3D, 0, 0, 0, 0, ...count, gl.RGBA_INTEGER, gl.UNSIGNED_BYTE, table);
    return {
      texture,
      levels,
      bricks: {
        wanted: selection.needed.length,
        drawn,
        waiting,
        resident: this.pool.resident,
        loading: this.inFlight.size + this.queue.length,
        complete: waiting === 0,
        // coarser than the view needs, for the budget
        limited: selection.limited,
        // the finest level the view needs of any brick in it
        finest: selection.leaves.reduce(
          (least, leaf) => (leaf.empty ? least : Math.min(least, leaf.level)),
          Infinity,
        ),
        gpuBytes: this.pool.bytes() + this.tables.size * table.length,
      },
    };
  }

  delete(gl) {
    clearTimeout(this.uploading);
    this.pool?.delete();
    for (const texture of this.tables.values()) gl.deleteTexture(texture);
    this.tables.clear();
  }
}
