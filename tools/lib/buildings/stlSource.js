// Buildings from STL (ASCII or binary), the geometry of uDALES, OpenFOAM and other CFD codes:
// triangles in the grid frame (metres east, north and up from the grid origin). Triangles that
// share vertices form one building; each triangle is a roof, wall or ground by its normal. The
// cells inside the closed surfaces are found by casting one vertical ray per column (parity of
// its crossings), so --mask-buildings can mark them missing and the viewer can tell whether the
// buildings hide every missing voxel.
import fs from 'node:fs';
import { InputError } from '../InputError.js';
import { layerCentre } from '../../../src/shared/levels.js';

const BINARY_HEADER = 84;
const BINARY_TRIANGLE = 50;
// cos of the angle from vertical within which a face is a roof (up) or ground (down)
const FLAT = 0.7;
const JITTER = 1.2345e-6;

/** Whether a file is STL, by its bytes: a binary one's size matches its count, or ASCII "solid … facet". */
export function isStl(file) {
  let fd;
  try {
    fd = fs.openSync(file, 'r');
    const head = Buffer.alloc(512);
    const read = fs.readSync(fd, head, 0, 512, 0);
    const size = fs.fstatSync(fd).size;
    if (read >= BINARY_HEADER && size === BINARY_HEADER + BINARY_TRIANGLE * head.readUInt32LE(80))
      return true;
    return /^\s*solid\b[\s\S]*\bfacet\b/i.test(head.subarray(0, read).toString('latin1'));
  } catch {
    return false;
  } finally {
    if (fd !== undefined) fs.closeSync(fd);
  }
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

export async function openStlBuildings(file) {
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
  const components = connectedComponents(triangles, valid);
  return {
    format: 'STL',
    crs: null,
    gridFrame: true,
    extent: null,
    skipped,
    choice: `${count} triangles in ${components.length} connected surface(s), in the grid frame`,
    markHidden(cells, grid) {
      markInside(triangles, valid, cells, grid);
    },
    async *buildings() {
      for (const [n, members] of components.entries()) {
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

/** Groups of valid triangles that share vertices (union-find over welded vertices). */
function connectedComponents(triangles, valid) {
  const count = valid.length;
  const parent = Int32Array.from({ length: count }, (_, t) => t);
  const find = (t) => {
    while (parent[t] !== t) t = parent[t] = parent[parent[t]];
    return t;
  };
  const owner = new Map();
  for (let t = 0; t < count; t++) {
    if (!valid[t]) continue;
    for (let v = 0; v < 3; v++) {
      const o = 9 * t + 3 * v;
      const key = `${triangles[o].toFixed(4)},${triangles[o + 1].toFixed(4)},${triangles[o + 2].toFixed(4)}`;
      const other = owner.get(key);
      if (other === undefined) owner.set(key, t);
      else parent[find(t)] = find(other);
    }
  }
  const groups = new Map();
  for (let t = 0; t < count; t++) {
    if (!valid[t]) continue;
    const root = find(t);
    if (!groups.has(root)) groups.set(root, []);
    groups.get(root).push(t);
  }
  return [...groups.values()];
}

/**
 * Marks the cells of `grid` whose centre lies inside the closed surfaces: per column, the
 * heights where a vertical ray through the column's centre crosses a triangle, sorted; between
 * the 1st and 2nd, 3rd and 4th … crossing lies solid.
 */
function markInside(triangles, valid, cells, grid) {
  const [nx, ny, nz] = grid.dimensions;
  const [dx, dy] = grid.spacing;
  const crossings = Array.from({ length: nx * ny }, () => []);
  for (let t = 0; t < valid.length; t++) {
    if (!valid[t]) continue;
    const [a, b, c] = ringOf(triangles, t);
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
  for (let column = 0; column < nx * ny; column++) {
    const heights = crossings[column].sort((p, q) => p - q);
    for (let n = 0; n + 1 < heights.length; n += 2)
      for (let k = 0; k < nz; k++) {
        const z = layerCentre(grid, k);
        if (z >= heights[n] && z <= heights[n + 1]) cells[column + nx * ny * k] = 1;
      }
  }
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
