// The one documented record of a volume's draws: `node.drawStats` on the VolumeData's x3dom node
// holds { draws, detail } (how many times the renderer has drawn it, and the level of detail of
// its last draw: null for PNG atlases, { level, finest } for a store read level by level, the
// bricks' { levels, complete, bricks } for a streamed store), and a `canyon-drawn` event on its
// element follows each draw. Export and recording wait on it for a finished picture, the footer
// shows its detail, the benchmarks time it and the tests wait on it.

/** Records one draw of `node` (an x3dom volume node) at `detail`. */
export function recordDraw(node, detail) {
  node.drawStats ??= { draws: 0, detail: null };
  node.drawStats.draws++;
  node.drawStats.detail = detail;
  node._xmlNode?.dispatchEvent?.(new CustomEvent('canyon-drawn', { detail: node.drawStats }));
}
