// Where to print the values on isolines (as matplotlib's clabel and the d3-contour examples do):
// a few places along each line, where it runs nearly straight over a label's length, away from
// the grid's border and the missing cells (d3-contour runs a line along both, and those stretches
// are no isoline), and apart from each other. Each value's longest line gets its label first,
// then the next longest lines, and only then second labels along them, so every value drawn is
// named somewhere before any is named twice. Works in the map's pixels (a vertical section's
// heights may be stretched), so the labels lie along the lines as they are seen.

/**
 * @param {object[]} lines d3-contour's contours ({ value, coordinates }: a MultiPolygon in grid
 *   units, image order, x to the east, y down)
 * @param {object} options size [nx, ny] (cells); missing(i, j) true where cell (i, j, image
 *   order) is missing; pixels [sx, sy] (pixels per cell as the map is drawn); text(value) the
 *   label; spacing (pixels between labels along a line, 150); most (labels in all, 16); charWidth
 *   (a character's pixels, 6.5)
 * @returns {{ value: number, text: string, x: number, y: number, angle: number }[]} each label's
 *   centre (grid units, image order) and angle (degrees clockwise on screen, −90..90: upright)
 */
export function contourLabels(lines, options) {
  const { spacing = 150, most = 16, charWidth = 6.5, text = String } = options;
  const rings = [];
  for (const line of lines) {
    const label = text(line.value);
    const width = label.length * charWidth + 6;
    const own = line.coordinates
      .flat()
      .map((ring) => ({
        value: line.value,
        text: label,
        width,
        ...ringCandidates(ring, width, spacing, options),
      }))
      .filter((ring) => ring.candidates.length > 0)
      .sort((a, b) => b.length - a.length);
    own.forEach((ring, rank) => rings.push({ ...ring, rank }));
  }
  rings.sort((a, b) => a.rank - b.rank || b.length - a.length);
  const placed = [];
  for (let round = 0; placed.length < most; round++) {
    let any = false;
    for (const ring of rings) {
      const candidate = ring.candidates[round];
      if (!candidate || placed.length >= most) continue;
      any = true;
      if (placed.some((other) => overlaps(candidate, ring.width, other))) continue;
      placed.push({ ...candidate, value: ring.value, text: ring.text, width: ring.width });
    }
    if (!any) break;
  }
  const [sx, sy] = options.pixels;
  return placed.map(({ value, text: label, px, py, angle }) => ({
    value,
    text: label,
    x: px / sx,
    y: py / sy,
    angle,
  }));
}

/** Two labels closer than their half widths and a gap (pixels, centre to centre). */
function overlaps({ px, py }, width, other) {
  return Math.hypot(px - other.px, py - other.py) < (width + other.width) / 2 + 8;
}

/**
 * The ring's length (pixels) and the places along it where a label of `width` pixels fits: every `spacing` pixels
 * from half a spacing on (a short ring: its middle), where the ring over the label's length is
 * nearly straight and clear of the border and the missing cells.
 */
function ringCandidates(ring, width, spacing, { size, missing, pixels }) {
  const [sx, sy] = pixels;
  const points = ring.map(([x, y]) => [x * sx, y * sy]);
  const along = [0];
  for (let n = 1; n < points.length; n++)
    along.push(along[n - 1] + Math.hypot(...points[n].map((v, a) => v - points[n - 1][a])));
  const length = along.at(-1);
  if (length < 2 * width) return { length, candidates: [] };
  const half = width / 2 + 2;
  const offsets = [];
  for (let s = spacing / 2; s < length - half; s += spacing) offsets.push(s);
  if (offsets.length === 0) offsets.push(length / 2);
  const clear = ([x, y]) => clearOf(x / sx, y / sy, size, missing);
  const candidates = [];
  // near each place, the first spot (by how far it moves) where the label fits
  const shifts = [0];
  for (let d = 4; d <= spacing / 3; d += 4) shifts.push(d, -d);
  for (const s of offsets) {
    const found = shifts
      .map((shift) => s + shift)
      .filter((at) => at >= half && at <= length - half)
      .map((at) => labelAt(points, along, at, half, clear))
      .find(Boolean);
    if (found) candidates.push(found);
  }
  return { length, candidates };
}

/**
 * A label centred at arc length `s` of a line (pixels), `half` its half length: its centre and
 * angle, or null where the line bends too much under it (its chord under 70 % of its length) or
 * leaves the isoline proper (`clear`).
 */
function labelAt(points, along, s, half, clear) {
  const [start, end] = [pointAt(points, along, s - half), pointAt(points, along, s + half)];
  const chord = Math.hypot(end[0] - start[0], end[1] - start[1]);
  if (chord < 0.7 * 2 * half) return null;
  if (!clear(start) || !clear(end)) return null;
  for (let n = indexAt(along, s - half); n < points.length && along[n] < s + half; n++)
    if (!clear(points[n])) return null;
  const [px, py] = pointAt(points, along, s);
  let angle = (Math.atan2(end[1] - start[1], end[0] - start[0]) * 180) / Math.PI;
  if (angle > 90) angle -= 180;
  if (angle < -90) angle += 180;
  return { px, py, angle };
}

/** The point at arc length `s` along a polyline with cumulative lengths `along`. */
function pointAt(points, along, s) {
  const n = Math.min(points.length - 1, Math.max(1, indexAt(along, s)));
  const span = along[n] - along[n - 1] || 1;
  const f = Math.min(1, Math.max(0, (s - along[n - 1]) / span));
  return points[n - 1].map((value, a) => value + f * (points[n][a] - value));
}

/** The first index whose cumulative length is at least `s` (a binary search: rings are long). */
function indexAt(along, s) {
  let [low, high] = [0, along.length];
  while (low < high) {
    const middle = (low + high) >> 1;
    if (along[middle] < s) low = middle + 1;
    else high = middle;
  }
  return low;
}

/**
 * Whether a point of a line (grid units) lies on an isoline proper: inside the border, every cell
 * whose centre is within 1.5 cells of it present (d3-contour runs a line through the centres of
 * the cells beside a missing one, and a line there is a building's edge).
 */
function clearOf(x, y, [nx, ny], missing) {
  if (x < 1 || y < 1 || x > nx - 1 || y > ny - 1) return false;
  for (let i = Math.max(0, Math.ceil(x - 2)); i <= Math.min(nx - 1, Math.floor(x + 1)); i++)
    for (let j = Math.max(0, Math.ceil(y - 2)); j <= Math.min(ny - 1, Math.floor(y + 1)); j++)
      if (missing(i, j)) return false;
  return true;
}
