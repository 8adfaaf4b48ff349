// Transfer function tables: 256 RGBA entries (bytes), indexed by code, alpha = opacity per voxel.

/**
 * The bench transfer function of ../shared/bench/peers (the same as the vtk.js peer draws):
 * code 0 transparent; over the window [low, high] of codes colour runs blue → green → red and
 * opacity rises linearly from 0 to maxOpacity; below the window blue and transparent, above it
 * red at maxOpacity.
 */
export function benchTransferFunction(low = 1, high = 255, maxOpacity = 0.05) {
  const table = new Uint8Array(1024);
  const mid = (low + high) / 2;
  for (let code = 1; code < 256; code++) {
    let rgb;
    let alpha;
    if (code <= low) [rgb, alpha] = [[0, 0, 1], 0];
    else if (code >= high) [rgb, alpha] = [[1, 0, 0], maxOpacity];
    else {
      const f = (code - low) / (high - low);
      rgb =
        code < mid
          ? [0, (code - low) / (mid - low), 1 - (code - low) / (mid - low)]
          : [(code - mid) / (high - mid), 1 - (code - mid) / (high - mid), 0];
      alpha = f * maxOpacity;
    }
    table.set([...rgb.map((c) => Math.round(c * 255)), Math.round(alpha * 255)], 4 * code);
  }
  return table;
}
