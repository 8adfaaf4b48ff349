// Buildings from STL (ASCII or binary), the geometry of uDALES, OpenFOAM and other CFD codes:
// triangles in the model's frame (metres east, north and up from the domain's origin), in which
// the grid's origin places the grid (a tile of a parallel run, uDALES's fielddump.XXX.YYY, has
// the coordinates of its part of the whole domain; see gridOffset). Triangles that share
// vertices form one building; each triangle is a roof, wall or floor by its normal. uDALES
// writes one connected surface, ground and buildings together: in a surface that is open (an
// edge of only one triangle), the horizontal triangles at its lowest height are the ground, left
// out, so that what they joined splits into buildings. Inside-ness is found by one vertical ray
// per column: between the 1st and 2nd, 3rd and 4th … crossing lies solid, which is exact for
// closed solids, whose every column crosses them an even number of times. A column crossing an
// open surface an odd number of times (a height field over the ground: a roof with no ground
// under it, or the ground alone) is closed by the floor, the geometry's lowest height: a
// crossing at the floor is the ground itself and is dropped, otherwise the floor is the lowest
// crossing. Closed solids never take that branch, so their cells are what parity gives, as
// before; --mask-buildings marks the cells missing and the viewer can tell whether the
// buildings hide every missing voxel.
import fs from 'node:fs';
import { InputError } from '../support/InputError.js';
import { layerCentre } from '../../src/shared/levels.js';

const BINARY_HEADER = 84;
const BINARY_TRIANGLE = 50;
// cos of the angle from vertical within which a face is a roof (up) or ground (down)
const FLAT = 0.7;
const JITTER = 1.2345e-6;
// metres within which a triangle lies at the floor (STL coordinates are 32-bit floats)
const FLOOR_TOLERANCE = 1e-3;

export const name = 'stl';
export const describes = 'an STL file (ASCII or binary)';

/** Whether a file is STL, by its bytes: a binary one's size matches its count, or ASCII "solid … facet". */
export function isStl(file) {
  let fd;
  try {
    fd = fs.openSync(file, 'r');
    const head = Buffer.alloc(512);
    const read = fs.readSync(fd, head, 0, 512, 0);
    return stlBytes(head.subarray(0, read), fs.fstatSync(fd).size);
  } catch {
    return false;
  } finally {
    if (fd !== undefined) fs.closeSync(fd);
  }
}

/** isStl from the first bytes the registry read (null: the file cannot be read). */
export function detect(file, head) {
  if (!head) return false;
  try {
    return stlBytes(head, fs.statSync(file).size);
  } catch {
    return false;
  }
}

function stlBytes(head, size) {
  if (
    head.length >= BINARY_HEADER &&
    size === BINARY_HEADER + BINARY_TRIANGLE * head.readUInt32LE(80)
  )
    return true;
  return /^\s*solid\b[\s\S]*\bfacet\b/i.test(head.toString('latin1'));
}

/** The triangles of an STL file as a Float64Array of 9 numbers per triangle. */
export function readStlTriangles(file) {
  const bytes = fs.readFileSync(file);
  const count = bytes.length >= BINARY_HEADER ? bytes.readUInt32LE(80) : -1;
  if (bytes.length === BINARY_HEADER + BINARY_TRIANGLE * count) {
    const triangles = new Float64Array(9 * count);
    for (let t = 0; t < count; t++)
      for (let v = 0; v < 9; v++)
        triangles[9 * t + v] = bytes.readFloatLE(BINARY_HEADER + BINARY_TRIANGLE * t + 12 + 4 * v);
    return triangles;
  }
  const text = bytes.toString('latin1');
  const vertices = [...text.matchAll(/\bvertex\s+(\S+)\s+(\S+)\s+(\S+)/gi)];
  if (!/^\s*solid\b/i.test(text) || vertices.length % 3 !== 0 || vertices.length === 0)
    throw new InputError(
      `${file}: not an STL file (neither a binary one whose size matches its triangle count nor ASCII "solid … facet … vertex")`,
    );
  const triangles = new Float64Array(vertices.length * 3);
  vertices.forEach((match, n) => {
    for (let a = 0; a < 3; a++) {
      const value = Number(match[a + 1]);
      if (!Number.isFinite(value))
        throw new InputError(
          `${file}: vertex ${n + 1} has the coordinate "${match[a + 1]}", not a number`,
        );
      triangles[3 * n + a] = value;
    }
  });
  return triangles;
}

export async function open(file) {
  const triangles = readStlTriangles(file);
  const count = triangles.length / 9;
  const skipped = {};
  const valid = new Uint8Array(count);
  for (let t = 0; t < count; t++) {
    const ok =
      triangles.subarray(9 * t, 9 * t + 9).every(Number.isFinite) && area(triangles, t) > 0;
    valid[t] = ok ? 1 : 0;
    if (!ok)
      skipped['degenerate or non-finite STL triangles'] =
        (skipped['degenerate or non-finite STL triangles'] ?? 0) + 1;
  }
  const surface = analyseSurface(triangles, valid);
  const { buildings, groundCount, floor } = surface;
  const ground = groundCount
    ? `, and ${groundCount} ground triangles at z = ${+floor.toFixed(3)} (not a building)`
    : '';
  return {
    format: 'STL',
    crs: null,
    gridFrame: true,
    extent: null,
    skipped,
    choice: `${count} triangles: ${buildings.length} building(s) by connectivity${ground}, in the model's frame`,
    gridOffset,
    markHidden(cells, grid) {
      markInside(triangles, surface, cells, grid);
    },
    async *buildings() {
      for (const [n, members] of buildings.entries()) {
        yield {
          id: `stl-${n + 1}`,
          surfaces: members.map((t) => ({
            semantic: semanticOf(triangles, t),
            rings: [ringOf(triangles, t)],
          })),
          oriented: false,
        };
      }
    },
  };
}

/**
 * Where the grid lies in the STL's frame, which is the model's own: the grid's origin when it
 * has no CRS (a field dump's x, y, z coordinates, those of the whole domain on a tile of a
 * parallel run), none when the grid is georeferenced (its origin is then a place on the map,
 * and the STL, which names no CRS, is taken in the grid's frame).
 */
export function gridOffset(grid) {
  if (!grid?.origin || grid.crs) return [0, 0, 0];
  return grid.origin.map((value) => value ?? 0);
}

/**
 * The surface's parts: vertices welded, whether the surface is open (an edge of only one
 * triangle), its floor (lowest height), the ground (in an open connected part, the horizontal
 * triangles at its lowest height: a uDALES ground plane) and the buildings (what connects when
 * the ground is taken away).
 */
function analyseSurface(triangles, valid) {
  const vertices = weldVertices(triangles, valid);
  const edgeOfOne = boundaryTriangles(vertices, valid);
  const parts = connectedComponents(vertices, valid);
  const isGround = new Uint8Array(valid.length);
  let floor = Infinity;
  for (const members of parts) {
    let low = Infinity;
    for (const t of members) low = Math.min(low, lowest(triangles, t));
    floor = Math.min(floor, low);
    if (!members.some((t) => edgeOfOne[t])) continue;
    for (const t of members) if (highest(triangles, t) - low <= FLOOR_TOLERANCE) isGround[t] = 1;
  }
  const standing = valid.map((ok, t) => (ok && !isGround[t] ? 1 : 0));
  return {
    valid,
    open: edgeOfOne.includes(1),
    floor,
    groundCount: isGround.reduce((sum, g) => sum + g, 0),
    buildings: connectedComponents(vertices, standing),
  };
}

function lowest(triangles, t) {
  return Math.min(triangles[9 * t + 2], triangles[9 * t + 5], triangles[9 * t + 8]);
}

function highest(triangles, t) {
  return Math.max(triangles[9 * t + 2], triangles[9 * t + 5], triangles[9 * t + 8]);
}

function ringOf(triangles, t) {
  const o = 9 * t;
  return [0, 1, 2].map((v) => [
    triangles[o + 3 * v],
    triangles[o + 3 * v + 1],
    triangles[o + 3 * v + 2],
  ]);
}

/** Twice the area's square, of triangle t (0 for a degenerate one). */
function area(triangles, t) {
  const [nx, ny, nz] = normal(triangles, t);
  return nx * nx + ny * ny + nz * nz;
}

function normal(triangles, t) {
  const o = 9 * t;
  const u = [0, 1, 2].map((a) => triangles[o + 3 + a] - triangles[o + a]);
  const v = [0, 1, 2].map((a) => triangles[o + 6 + a] - triangles[o + a]);
  return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
}

function semanticOf(triangles, t) {
  const [nx, ny, nz] = normal(triangles, t);
  const up = nz / Math.hypot(nx, ny, nz);
  return up > FLAT ? 'roof' : up < -FLAT ? 'ground' : 'wall';
}

/** One number per corner of each valid triangle (3 per triangle): equal where vertices coincide. */
function weldVertices(triangles, valid) {
  const ids = new Int32Array(3 * valid.length).fill(-1);
  const seen = new Map();
  for (let t = 0; t < valid.length; t++) {
    if (!valid[t]) continue;
    for (let v = 0; v < 3; v++) {
      const o = 9 * t + 3 * v;
      const key = `${triangles[o].toFixed(4)},${triangles[o + 1].toFixed(4)},${triangles[o + 2].toFixed(4)}`;
      if (!seen.has(key)) seen.set(key, seen.size);
      ids[3 * t + v] = seen.get(key);
    }
  }
  return { ids, count: seen.size };
}

/** Which valid triangles have an edge no other triangle has (the rim of an open surface). */
function boundaryTriangles({ ids, count }, valid) {
  const uses = new Map();
  const edgeKey = (t, e) => {
    const [a, b] = [ids[3 * t + e], ids[3 * t + ((e + 1) % 3)]];
    return a < b ? a * count + b : b * count + a;
  };
  for (let t = 0; t < valid.length; t++)
    if (valid[t])
      for (let e = 0; e < 3; e++) uses.set(edgeKey(t, e), (uses.get(edgeKey(t, e)) ?? 0) + 1);
  const rim = new Uint8Array(valid.length);
  for (let t = 0; t < valid.length; t++)
    if (valid[t]) for (let e = 0; e < 3; e++) if (uses.get(edgeKey(t, e)) === 1) rim[t] = 1;
  return rim;
}

/** Groups of the triangles flagged in `members` that share vertices (union-find). */
function connectedComponents({ ids }, members) {
  const count = members.length;
  const parent = Int32Array.from({ length: count }, (_, t) => t);
  const find = (t) => {
    while (parent[t] !== t) t = parent[t] = parent[parent[t]];
    return t;
  };
  const owner = new Map();
  for (let t = 0; t < count; t++) {
    if (!members[t]) continue;
    for (let v = 0; v < 3; v++) {
      const other = owner.get(ids[3 * t + v]);
      if (other === undefined) owner.set(ids[3 * t + v], t);
      else parent[find(t)] = find(other);
    }
  }
  const groups = new Map();
  for (let t = 0; t < count; t++) {
    if (!members[t]) continue;
    const root = find(t);
    if (!groups.has(root)) groups.set(root, []);
    groups.get(root).push(t);
  }
  return [...groups.values()];
}

/**
 * Marks the cells of `grid` whose centre lies inside the surface: per column, the heights where
 * a vertical ray through the column's centre crosses a triangle, sorted; between the 1st and
 * 2nd, 3rd and 4th … crossing lies solid. An open surface is closed by its floor where a column
 * crosses it an odd number of times (see the top of this file).
 */
function markInside(triangles, surface, cells, grid) {
  const [nx, ny, nz] = grid.dimensions;
  const offset = gridOffset(grid);
  const floor = surface.floor - offset[2];
  const crossings = columnCrossings(triangles, surface.valid, grid, offset);
  for (let column = 0; column < nx * ny; column++) {
    const heights = crossings[column].sort((p, q) => p - q);
    if (surface.open && heights.length % 2 === 1) {
      // the ground itself closes nothing; a roof with no ground under it stands on the floor
      if (heights[0] - floor <= FLOOR_TOLERANCE) heights.shift();
      else heights.unshift(floor);
    }
    for (let n = 0; n + 1 < heights.length; n += 2)
      for (let k = 0; k < nz; k++) {
        const z = layerCentre(grid, k);
        if (z >= heights[n] && z <= heights[n + 1]) cells[column + nx * ny * k] = 1;
      }
  }
}

/** Per column of the grid, the heights (above its bottom) where its centre line meets a triangle. */
function columnCrossings(triangles, valid, grid, offset) {
  const [nx, ny] = grid.dimensions;
  const [dx, dy] = grid.spacing;
  const crossings = Array.from({ length: nx * ny }, () => []);
  for (let t = 0; t < valid.length; t++) {
    if (!valid[t]) continue;
    const [a, b, c] = ringOf(triangles, t).map((point) => point.map((v, axis) => v - offset[axis]));
    const i0 = Math.max(0, Math.ceil(Math.min(a[0], b[0], c[0]) / dx - 0.5));
    const i1 = Math.min(nx - 1, Math.floor(Math.max(a[0], b[0], c[0]) / dx - 0.5));
    const j0 = Math.max(0, Math.ceil(Math.min(a[1], b[1], c[1]) / dy - 0.5));
    const j1 = Math.min(ny - 1, Math.floor(Math.max(a[1], b[1], c[1]) / dy - 0.5));
    for (let j = j0; j <= j1; j++)
      for (let i = i0; i <= i1; i++) {
        // off the centre by a hair, so that a ray never runs exactly along a shared edge
        const z = crossingHeight(a, b, c, (i + 0.5 + JITTER) * dx, (j + 0.5 + JITTER / 3) * dy);
        if (z !== null) crossings[i + nx * j].push(z);
      }
  }
  return crossings;
}

/** The z where the vertical line through (x, y) meets triangle abc, or null. */
function crossingHeight(a, b, c, x, y) {
  const d = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  if (d === 0) return null;
  const u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / d;
  const v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / d;
  if (u < 0 || v < 0 || u + v > 1) return null;
  return a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]);
}
