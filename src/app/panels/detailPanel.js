// The level of detail of a volume drawn from a Zarr store, in the footer: the level shown (0 the
// grid, each next half as fine) while finer ones load, then "full detail" (or the finest the GPU
// budget allows). A streamed store (bricks) says the levels drawn, whether every brick in view
// has the level the view needs, and the bricks and GPU memory it holds. Datasets of PNG atlases
// are always at full detail and show nothing here (#detail, in the footer of index.html).
const byId = (id) => document.getElementById(id);

export const detailPanel = {
  name: 'detail',
  keys: [],
  /** @returns {{ timer: number, update(): void }} */
  mount: ({ scene }) => followDetail(scene.volume),
};

/** Keeps #detail up to date with the volume node's last drawn level. */
function followDetail(volume) {
  const label = byId('detail');
  const update = () => {
    const detail = volume.drawStats?.detail;
    label.hidden = !detail;
    if (!detail) return;
    const [text, more] = detail.bricks ? brickText(detail) : [levelText(detail), ''];
    label.textContent = text;
    label.title = more ? `${text}; ${more}` : text;
  };
  update();
  return { timer: setInterval(update, 300), update };
}

function levelText({ level, finest }) {
  if (level > finest) return `detail: level ${level}, refining to ${finest}…`;
  return level === 0 ? 'full detail' : `detail: level ${level} (the finest the GPU budget allows)`;
}

/** The footer's short text, and the rest (the bricks held) for its title. */
function brickText({ levels: [coarsest, finest], bricks }) {
  const held = `${bricks.resident} bricks on the GPU (${Math.round(bricks.gpuBytes / 2 ** 20)} MB), ${bricks.loading} loading`;
  const drawn = coarsest === finest ? `level ${finest}` : `levels ${coarsest}–${finest}`;
  if (!bricks.complete) return [`detail: ${drawn}, refining…`, held];
  if (bricks.limited) return [`detail: ${drawn} (the finest the GPU budget allows)`, held];
  return [coarsest === 0 ? 'full detail' : `detail: ${drawn}, as the view needs`, held];
}
