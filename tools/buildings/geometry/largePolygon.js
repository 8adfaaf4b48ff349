// Triangulation of polygons with many vertices (a footprint traced at millimetres, 10⁶ points).
// earcut 3 clips each ear and moves on to the next vertex, so along a convex run it builds a fan
// from one vertex whose triangles grow until each ear test scans the whole ring: quadratic
// (80 000 points on a circle: 10 s; 10⁶: hours). Here, passes clip local ears first, skipping
// the vertex after each clip so that triangles stay small, each ear tested against the vertices
// of the cells of a hash grid its bounding box covers; earcut then gets what is left (a few
// thousand vertices at most, usually). A convex vertex whose triangle holds no other vertex is
// an ear of a simple polygon (with holes too: no edge can cross the triangle without a vertex
// inside), so every pass keeps the remaining polygon simple.
import earcut from 'earcut';

// below this many vertices earcut alone is quick
const LARGE = 4096;
// an ear whose box covers more cells than this is left to earcut (a long thin triangle)
const MAX_CELLS = 16;
// passes stop when one clips less than this share of the vertices
const MIN_PROGRESS = 0.05;

/**
 * The rings of a large footprint [[x, y], …] without the vertices that lie within `tolerance`
 * of the line their run of neighbours follows (an outline sampled every millimetre along a
 * curve keeps a vertex every metre or so): one pass per ring, each run of dropped vertices held
 * in a sleeve of directions from its first vertex (Zhao and Saalfeld). Rings of fewer vertices
 * in all than LARGE come back unchanged, as do rings that would fall below 3 vertices.
 */
export function simplifyLargeRings(rings, tolerance) {
  if (rings.reduce((sum, ring) => sum + ring.length, 0) < LARGE) return rings;
  return rings.map((ring) => {
    const kept = simplifyRing(ring, tolerance);
    return kept.length >= 3 ? kept : ring;
  });
}

function simplifyRing(ring, tolerance) {
  const count = ring.length;
  const kept = [];
  for (let anchor = 0; anchor < count;) {
    kept.push(ring[anchor]);
    const [ax, ay] = ring[anchor];
    // the directions (angles from the first point's) a line from the anchor may still take,
    // and how far the run has gone: a point more than `tolerance` behind that (a turn back)
    // ends it
    let [low, high, reach] = [-Math.PI, Math.PI, 0];
    let reference = null;
    let end = anchor + 1;
    for (let n = anchor + 1; n <= count; n++) {
      const [dx, dy] = [ring[n % count][0] - ax, ring[n % count][1] - ay];
      const distance = Math.hypot(dx, dy);
      if (!(distance > 0 && distance > reach - tolerance)) break;
      // a point within tolerance of the anchor is near any line from it: no constraint, and
      // no reference direction (its own would be noise)
      if (distance <= tolerance) {
        end = n;
        continue;
      }
      reference ??= [dx / distance, dy / distance];
      const angle = Math.atan2(
        reference[0] * dy - reference[1] * dx,
        reference[0] * dx + reference[1] * dy,
      );
      if (angle < low || angle > high) break;
      end = n;
      const slack = Math.asin(tolerance / distance);
      [low, high] = [Math.max(low, angle - slack), Math.min(high, angle + slack)];
      reach = Math.max(reach, distance);
    }
    anchor = end;
  }
  return kept;
}

/**
 * Triangles (vertex indices, as earcut returns them) of a 2D polygon: flat [x0, y0, x1, y1 …],
 * holes the vertex index where each hole ring starts.
 */
export function triangulateFlat(flat, holes = []) {
  const count = flat.length / 2;
  if (count < LARGE) return earcut(flat, holes, 2);
  const rings = linkRings(flat, [0, ...holes, count]);
  const triangles = [];
  for (;;) {
    const alive = rings.reduce((sum, ring) => sum + ring.size, 0);
    if (alive < LARGE) break;
    const t0 = performance.now();
    const clipped = clipPass(flat, rings, triangles);
    if (process.env.DEBUG_LP)
      console.log('pass', alive, clipped, (performance.now() - t0).toFixed(0));
    if (clipped < MIN_PROGRESS * alive) break;
  }
  const { rest, restHoles, original } = remaining(flat, rings);
  const t1 = performance.now();
  for (const index of earcut(rest, restHoles, 2)) triangles.push(original[index]);
  if (process.env.DEBUG_LP)
    console.log('earcut', original.length, (performance.now() - t1).toFixed(0));
  return triangles;
}

/** Each ring as a circular list (next/prev over all vertices) with its interior on the left. */
function linkRings(flat, starts) {
  const count = flat.length / 2;
  const next = new Int32Array(count);
  const prev = new Int32Array(count);
  const rings = [];
  for (let r = 0; r + 1 < starts.length; r++) {
    const [start, end] = [starts[r], starts[r + 1]];
    if (end - start < 3) continue;
    let area = 0;
    for (let n = start, m = end - 1; n < end; m = n++)
      area += flat[2 * m] * flat[2 * n + 1] - flat[2 * n] * flat[2 * m + 1];
    // the outline counter-clockwise, holes clockwise
    const forward = r === 0 ? area > 0 : area < 0;
    for (let n = start; n < end; n++) {
      const after = n + 1 < end ? n + 1 : start;
      if (forward) [next[n], prev[after]] = [after, n];
      else [prev[n], next[after]] = [after, n];
    }
    rings.push({ head: start, size: end - start });
  }
  return Object.assign(rings, { next, prev });
}

/**
 * A hash grid of the living vertices: cells about one vertex each (sized from a first count of
 * the occupied cells, as outlines fill a curve, not the box), vertex lists packed in one array.
 */
function vertexGrid(flat, rings) {
  const living = new Int32Array(rings.reduce((sum, ring) => sum + ring.size, 0));
  let count = 0;
  for (const ring of rings)
    for (let s = 0, n = ring.head; s < ring.size; s++, n = rings.next[n]) living[count++] = n;
  let [minX, minY, maxX, maxY] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const n of living) {
    [minX, maxX] = [Math.min(minX, flat[2 * n]), Math.max(maxX, flat[2 * n])];
    [minY, maxY] = [Math.min(minY, flat[2 * n + 1]), Math.max(maxY, flat[2 * n + 1])];
  }
  const side = Math.max(maxX - minX, maxY - minY) || 1;
  let grid = packedGrid(flat, living, minX, minY, side / Math.sqrt(count));
  // a curve through the box holds count / occupied vertices a cell: shrink the cells that much
  const perCell = count / grid.occupied;
  if (perCell > 2) grid = packedGrid(flat, living, minX, minY, grid.cell / perCell);
  return grid;
}

function packedGrid(flat, living, minX, minY, cell) {
  // cell (i, j) as one number, exact while both stay below 2^26
  const columns = 67108864;
  const keyOf = (n) =>
    Math.floor((flat[2 * n] - minX) / cell) * columns + Math.floor((flat[2 * n + 1] - minY) / cell);
  const bucketOf = new Map();
  const buckets = new Int32Array(living.length);
  for (let m = 0; m < living.length; m++) {
    const key = keyOf(living[m]);
    let bucket = bucketOf.get(key);
    if (bucket === undefined) bucketOf.set(key, (bucket = bucketOf.size));
    buckets[m] = bucket;
  }
  const starts = new Int32Array(bucketOf.size + 1);
  for (const bucket of buckets) starts[bucket + 1]++;
  for (let b = 0; b < bucketOf.size; b++) starts[b + 1] += starts[b];
  const vertices = new Int32Array(living.length);
  const filled = starts.slice(0, -1);
  for (let m = 0; m < living.length; m++) vertices[filled[buckets[m]]++] = living[m];
  return {
    cell,
    occupied: bucketOf.size,
    column: (x) => Math.floor((x - minX) / cell),
    row: (y) => Math.floor((y - minY) / cell),
    /** Calls visit(vertex) for the vertices of cell (i, j) until it returns true. */
    some(i, j, visit) {
      const bucket = bucketOf.get(i * columns + j);
      if (bucket === undefined) return false;
      for (let v = starts[bucket]; v < starts[bucket + 1]; v++) if (visit(vertices[v])) return true;
      return false;
    },
  };
}

/** One pass of local ear clipping over every ring; returns how many vertices it clipped. */
function clipPass(flat, rings, triangles) {
  const { next, prev } = rings;
  const grid = vertexGrid(flat, rings);
  let clipped = 0;
  for (const ring of rings) {
    let b = ring.head;
    for (let steps = ring.size; steps > 0 && ring.size > 3; steps--) {
      const [a, c] = [prev[b], next[b]];
      if (!isLocalEar(flat, grid, a, b, c)) {
        b = c;
        continue;
      }
      triangles.push(a, b, c);
      next[a] = c;
      prev[c] = a;
      if (ring.head === b) ring.head = c;
      ring.size--;
      clipped++;
      // skipping c keeps the next triangle beside this one instead of fanning out from a
      b = next[c];
      steps--;
    }
  }
  return clipped;
}

/** Whether b (between a and c) is convex and its triangle holds no other vertex. */
function isLocalEar(flat, grid, a, b, c) {
  const [ax, ay, bx, by, cx, cy] = [
    flat[2 * a],
    flat[2 * a + 1],
    flat[2 * b],
    flat[2 * b + 1],
    flat[2 * c],
    flat[2 * c + 1],
  ];
  if ((bx - ax) * (cy - by) - (by - ay) * (cx - bx) <= 0) return false;
  const [i0, i1] = [grid.column(Math.min(ax, bx, cx)), grid.column(Math.max(ax, bx, cx))];
  const [j0, j1] = [grid.row(Math.min(ay, by, cy)), grid.row(Math.max(ay, by, cy))];
  if ((i1 - i0 + 1) * (j1 - j0 + 1) > MAX_CELLS) return false;
  // on an edge or a corner counts as inside: a touching ring or a repeated vertex
  const inside = (p) => {
    if (p === a || p === b || p === c) return false;
    const [px, py] = [flat[2 * p], flat[2 * p + 1]];
    return (
      (bx - ax) * (py - ay) - (by - ay) * (px - ax) >= 0 &&
      (cx - bx) * (py - by) - (cy - by) * (px - bx) >= 0 &&
      (ax - cx) * (py - cy) - (ay - cy) * (px - cx) >= 0
    );
  };
  for (let i = i0; i <= i1; i++)
    for (let j = j0; j <= j1; j++) if (grid.some(i, j, inside)) return false;
  return true;
}

/** The vertices left, as earcut's input, with each one's index in the original polygon. */
function remaining(flat, rings) {
  const rest = [];
  const restHoles = [];
  const original = [];
  for (const [r, ring] of rings.entries()) {
    if (r > 0) restHoles.push(original.length);
    let n = ring.head;
    for (let s = 0; s < ring.size; s++, n = rings.next[n]) {
      rest.push(flat[2 * n], flat[2 * n + 1]);
      original.push(n);
    }
  }
  return { rest, restHoles, original };
}
