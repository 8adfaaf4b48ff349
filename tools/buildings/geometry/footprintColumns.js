// The grid columns a footprint stands on: those whose cell centre lies inside its outline and
// outside its holes. Shared by the sample generator (which makes its mask so) and the converter
// (which checks that buildings hide a volume's missing voxels). One scan line per grid row, so
// a footprint of 10⁶ vertices costs its edges and its cells, not their product.

/**
 * Calls visit(i, j) for every column of `grid` ({ dimensions, spacing }, coordinates in metres
 * from its corner) whose centre lies inside the footprint [outer, ...holes] (even-odd rule),
 * rows in order, columns in order within a row.
 */
export function footprintColumns(rings, { dimensions, spacing }, visit) {
  const [nx, ny] = dimensions;
  const [dx, dy] = spacing;
  const rows = rowCrossings(rings, ny, dy);
  for (const j of [...rows.keys()].sort((a, b) => a - b)) {
    const crossings = rows.get(j).sort((a, b) => a - b);
    // a centre is inside when an odd number of crossings lie at or left of it
    for (let k = 0; k + 1 < crossings.length; k += 2) {
      let i = Math.max(0, Math.ceil(crossings[k] / dx - 0.5));
      while (i > 0 && (i - 0.5) * dx >= crossings[k]) i--;
      while ((i + 0.5) * dx < crossings[k]) i++;
      for (; i < nx && (i + 0.5) * dx < crossings[k + 1]; i++) visit(i, j);
    }
  }
}

/**
 * Per grid row j, the x at which the row's centre line y = (j + ½) dy crosses the rings' edges,
 * by insideRing's rule (an edge counts when one end lies above y and the other not) and formula,
 * so that both agree on every centre.
 */
function rowCrossings(rings, ny, dy) {
  const rows = new Map();
  for (const ring of rings) {
    for (let a = 0, b = ring.length - 1; a < ring.length; b = a++) {
      const [xa, ya] = ring[a];
      const [xb, yb] = ring[b];
      const first = Math.max(0, Math.floor(Math.min(ya, yb) / dy - 0.5));
      const last = Math.min(ny - 1, Math.ceil(Math.max(ya, yb) / dy - 0.5));
      for (let j = first; j <= last; j++) {
        const y = (j + 0.5) * dy;
        if (ya > y === yb > y) continue;
        const x = ((xb - xa) * (y - ya)) / (yb - ya) + xa;
        const list = rows.get(j);
        if (list) list.push(x);
        else rows.set(j, [x]);
      }
    }
  }
  return rows;
}
