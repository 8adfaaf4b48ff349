// A one-line progress bar on a terminal (frames done, MB/s); silent elsewhere.

export function progressBar(stream, { enabled = stream.isTTY } = {}) {
  if (!enabled) return { update() {}, done() {} };
  let shown = false;
  return {
    update({ phase, done, total, bytes, seconds }) {
      const width = 30;
      const filled = total > 0 ? Math.round((done / total) * width) : 0;
      const rate = seconds > 0 ? bytes / 1e6 / seconds : 0;
      const line = `${phase.padEnd(6)} [${'#'.repeat(filled)}${' '.repeat(width - filled)}] ${done}/${total} frames  ${rate.toFixed(1)} MB/s`;
      stream.write(`\r${line}\x1b[K`);
      shown = true;
    },
    done() {
      if (shown) stream.write('\r\x1b[K');
    },
  };
}
