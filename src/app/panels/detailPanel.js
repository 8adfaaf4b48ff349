// The level of detail of a volume drawn from a Zarr store, in the footer: the level shown (0 the
// grid, each next half as fine) while finer ones load, then "full detail" (or the finest the GPU
// budget allows). Datasets of PNG atlases are always at full detail and show nothing here.
const byId = (id) => document.getElementById(id);

/** Keeps #detail up to date with the volume node's last drawn level. */
export function detailPanel({ volume }) {
  const label = byId('detail');
  const update = () => {
    const detail = volume._canyonDetail;
    label.hidden = !detail;
    if (!detail) return;
    label.textContent =
      detail.level > detail.finest
        ? `detail: level ${detail.level}, refining to ${detail.finest}…`
        : detail.level === 0
          ? 'full detail'
          : `detail: level ${detail.level} (the finest the GPU budget allows)`;
  };
  update();
  return { timer: setInterval(update, 300), update };
}
