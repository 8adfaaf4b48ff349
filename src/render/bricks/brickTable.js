// The indirection table of a frame drawn from bricks: one entry per brick of the grid's finest
// level (x fastest), saying where in the brick pool the ray caster finds that part of the
// volume and at which level of detail: red, green, blue the pool slot, alpha the level + 1; a
// brick that can show nothing is 128 + level + 1 (stepped through, never sampled), and 0 means
// nothing is there to draw (outside the view). A brick chosen at a level whose data has not come
// yet is drawn from its nearest resident coarser brick, so the view never waits. Pure.
import { ancestorBrick } from './brickGrid.js';

export const EMPTY_FLAG = 128;

/**
 * @param {object} grid brickGrid()
 * @param {object[]} leaves selectBricks()' leaves ({ level, b, empty })
 * @param {(level: number, b: number[]) => number[] | null} slotOf a resident brick's slot
 * @returns {{ table: Uint8Array, drawn: number, finer: number, levels: number[] }} the table,
 *   the leaves drawn at their own level, those still waiting for it, and [coarsest, finest]
 *   level drawn (null when none is)
 */
export function brickTable(grid, leaves, slotOf) {
  const [cx, cy, cz] = grid.levels[0].count;
  const table = new Uint8Array(cx * cy * cz * 4);
  let drawn = 0;
  let waiting = 0;
  let levels = null;
  for (const leaf of leaves) {
    let entry = null;
    if (leaf.empty) entry = [0, 0, 0, EMPTY_FLAG + leaf.level + 1];
    else
      for (let level = leaf.level; level <= grid.coarsest && !entry; level++) {
        const slot = slotOf(level, ancestorBrick(leaf.b, leaf.level, level));
        if (!slot) continue;
        entry = [...slot, level + 1];
        if (level === leaf.level) drawn++;
        else waiting++;
        levels = levels ? [Math.max(levels[0], level), Math.min(levels[1], level)] : [level, level];
      }
    if (!leaf.empty && !entry) waiting++;
    if (!entry) continue;
    const span = 2 ** leaf.level;
    const [x0, y0, z0] = leaf.b.map((c) => c * span);
    for (let z = z0; z < Math.min(z0 + span, cz); z++)
      for (let y = y0; y < Math.min(y0 + span, cy); y++)
        for (let x = x0; x < Math.min(x0 + span, cx); x++)
          table.set(entry, 4 * (x + cx * (y + cy * z)));
  }
  return { table, drawn, waiting, levels };
}
