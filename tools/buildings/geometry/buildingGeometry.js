// Building geometry as triangles: footprints extruded into walls, roofs and floors, and LoD1/LoD2
// polygons triangulated in their own plane (earcut, holes kept; large ones through largePolygon). Every triangle is wound so that
// its normal points out of the building. Pure functions over plain arrays.
import { simplifyLargeRings, triangulateFlat } from './largePolygon.js';
import { cross, dot, length, subtract } from '../../../src/shared/vector3.js';

export const SEMANTICS = ['roof', 'wall', 'ground'];
// how far a vertex of a large footprint may lie from its neighbours' line and still be dropped
const SIMPLIFY_METRES = 0.005;

/** CityGML and CityJSON semantic surface types, as the kinds of surface Canyon draws. */
export const SURFACE_TYPES = {
  RoofSurface: 'roof',
  WallSurface: 'wall',
  GroundSurface: 'ground',
  OuterFloorSurface: 'ground',
  OuterCeilingSurface: 'roof',
  ClosureSurface: 'other',
};

/** Whether (x, y) lies inside a 2D ring [[x, y], …] (even-odd rule). */
export function insideRing(ring, x, y) {
  let inside = false;
  for (let a = 0, b = ring.length - 1; a < ring.length; b = a++) {
    const [xa, ya] = ring[a];
    const [xb, yb] = ring[b];
    if (ya > y !== yb > y && x < ((xb - xa) * (y - ya)) / (yb - ya) + xa) inside = !inside;
  }
  return inside;
}

/** Signed area of a 2D ring [[x, y], …] (positive = counter-clockwise). */
export function signedArea(ring) {
  let sum = 0;
  for (let n = 0, m = ring.length - 1; n < ring.length; m = n++)
    sum += ring[m][0] * ring[n][1] - ring[n][0] * ring[m][1];
  return sum / 2;
}

/** Newell's normal of a 3D ring (not normalised; its length is twice the area). */
export function newellNormal(ring) {
  let x = 0;
  let y = 0;
  let z = 0;
  for (let n = 0, m = ring.length - 1; n < ring.length; m = n++) {
    const [ax, ay, az] = ring[m];
    const [bx, by, bz] = ring[n];
    x += (ay - by) * (az + bz);
    y += (az - bz) * (ax + bx);
    z += (ax - bx) * (ay + by);
  }
  return [x, y, z];
}

/** Drops a repeated closing vertex and consecutive duplicates. */
export function openRing(ring) {
  const out = [];
  for (const point of ring) {
    const last = out[out.length - 1];
    if (!last || point.some((value, axis) => Math.abs(value - last[axis]) > 1e-9)) out.push(point);
  }
  while (
    out.length > 1 &&
    out[0].every((value, axis) => Math.abs(value - out[out.length - 1][axis]) <= 1e-9)
  )
    out.pop();
  return out;
}

/**
 * Triangulates a planar 3D polygon [outer, ...holes] in its own plane.
 * @returns {{ triangles: number[][][], normal: number[], degenerate: boolean, distorted: boolean }}
 *   triangles wound like the outer ring (normal = its Newell normal, unit length); distorted
 *   when the triangles' area differs from the polygon's (self-intersection)
 */
export function triangulatePolygon(rings) {
  return runSteps(triangulatePolygonSteps(rings));
}

/**
 * triangulatePolygon as steps: yields { flat, holes } (the 2D polygon, as earcut takes it) and
 * goes on with the triangle indices it is sent, so that a caller may triangulate large
 * polygons off its thread (runStepsAsync).
 */
export function* triangulatePolygonSteps(rings) {
  const clean = rings.map(openRing).filter((ring) => ring.length >= 3);
  if (clean.length === 0)
    return { triangles: [], normal: [0, 0, 1], degenerate: true, distorted: false };
  const newell = newellNormal(clean[0]);
  const area = length(newell) / 2;
  // (an infinite area: coordinates so large, 1e308 say, that their products overflow)
  if (!(area > 1e-6 && area < Infinity))
    return { triangles: [], normal: [0, 0, 1], degenerate: true, distorted: false };
  const normal = newell.map((value) => value / (2 * area));
  // project onto the plane of the two axes other than the normal's dominant one
  const dominant = normal.map(Math.abs).indexOf(Math.max(...normal.map(Math.abs)));
  const [u, v] = [
    [1, 2],
    [2, 0],
    [0, 1],
  ][dominant];
  const flat = [];
  const holes = [];
  const points = [];
  for (const [n, ring] of clean.entries()) {
    if (n > 0) holes.push(points.length);
    for (const point of ring) {
      flat.push(point[u], point[v]);
      points.push(point);
    }
  }
  const indices = yield { flat, holes };
  const triangles = [];
  let triangulated = 0;
  for (let n = 0; n < indices.length; n += 3) {
    let triangle = [points[indices[n]], points[indices[n + 1]], points[indices[n + 2]]];
    const facing = cross(subtract(triangle[1], triangle[0]), subtract(triangle[2], triangle[0]));
    if (dot(facing, normal) < 0) triangle = [triangle[0], triangle[2], triangle[1]];
    triangulated += length(facing) / 2;
    triangles.push(triangle);
  }
  const holeArea = clean.slice(1).reduce((sum, ring) => sum + length(newellNormal(ring)) / 2, 0);
  const expected = area - holeArea;
  const distorted =
    triangles.length === 0 || Math.abs(triangulated - expected) > 0.01 * Math.max(expected, 1e-6);
  return { triangles, normal, degenerate: false, distorted };
}

/**
 * Extrudes a footprint [outer, ...holes] (2D rings) from `base` to `top`.
 * @returns {{ roof: number[][][], wall: number[][][], ground: number[][][], degenerate: boolean, distorted: boolean }}
 */
export function extrudeFootprint(rings, base, top) {
  return runSteps(extrudeFootprintSteps(rings, base, top));
}

/** Runs triangulation steps here, each polygon through triangulateFlat. */
export function runSteps(steps) {
  let step = steps.next();
  while (!step.done) step = steps.next(triangulateFlat(step.value.flat, step.value.holes));
  return step.value;
}

/** Runs triangulation steps, each polygon through `triangulate` (async: a worker, say). */
export async function runStepsAsync(steps, triangulate) {
  let step = steps.next();
  while (!step.done) step = steps.next(await triangulate(step.value));
  return step.value;
}

/** extrudeFootprint as steps (see triangulatePolygonSteps). */
export function* extrudeFootprintSteps(rings, base, top) {
  // buildings.x3d holds centimetres: detail within half of one of a line is not worth a wall
  const clean = simplifyLargeRings(
    rings.map(openRing).filter((ring) => ring.length >= 3),
    SIMPLIFY_METRES,
  );
  const result = { roof: [], wall: [], ground: [], degenerate: false, distorted: false };
  if (clean.length === 0 || !(top > base)) return { ...result, degenerate: true };
  // outline counter-clockwise, holes clockwise: the inside is then on the left of every edge
  const oriented = clean.map((ring, n) => {
    const counterClockwise = signedArea(ring) > 0;
    return (n === 0) === counterClockwise ? ring : [...ring].reverse();
  });
  const roof = yield* triangulatePolygonSteps(
    oriented.map((ring) => ring.map(([x, y]) => [x, y, top])),
  );
  if (roof.degenerate) return { ...result, degenerate: true };
  result.distorted = roof.distorted;
  result.roof = roof.triangles;
  result.ground = roof.triangles.map(([a, b, c]) => [a, c, b].map(([x, y]) => [x, y, base]));
  for (const ring of oriented) {
    for (let n = 0; n < ring.length; n++) {
      const [ax, ay] = ring[n];
      const [bx, by] = ring[(n + 1) % ring.length];
      const a0 = [ax, ay, base];
      const b0 = [bx, by, base];
      const b1 = [bx, by, top];
      const a1 = [ax, ay, top];
      result.wall.push([a0, b0, b1], [a0, b1, a1]);
    }
  }
  return result;
}

/**
 * Orients and sorts a building's 3D surfaces ({ semantic?, rings }) into roof, wall and ground
 * triangles. Roofs face up, floors down; walls keep the file's orientation (CityGML's is outward)
 * unless most of them face into the building, when the file's convention is taken as reversed
 * (`trustOrientation` skips that test, for geometry made already outward).
 */
export function surfaceTriangles(surfaces, options) {
  return runSteps(surfaceTrianglesSteps(surfaces, options));
}

/** surfaceTriangles as steps (see triangulatePolygonSteps). */
export function* surfaceTrianglesSteps(surfaces, { trustOrientation = false } = {}) {
  const result = { roof: [], wall: [], ground: [], degenerate: 0, distorted: 0 };
  const faces = [];
  for (const surface of surfaces) {
    const polygon = yield* triangulatePolygonSteps(surface.rings);
    if (polygon.degenerate) {
      result.degenerate++;
      continue;
    }
    if (polygon.distorted) result.distorted++;
    const semantic = SEMANTICS.includes(surface.semantic)
      ? surface.semantic
      : polygon.normal[2] > 0.7
        ? 'roof'
        : polygon.normal[2] < -0.7
          ? 'ground'
          : 'wall';
    faces.push({ semantic, polygon });
  }
  const all = faces.flatMap((face) => face.polygon.triangles.flat());
  const centre = all
    .reduce((sum, point) => [sum[0] + point[0], sum[1] + point[1], sum[2] + point[2]], [0, 0, 0])
    .map((value) => value / Math.max(1, all.length));
  let inward = 0;
  let outward = 0;
  for (const face of faces) {
    if (face.semantic !== 'wall') continue;
    const points = face.polygon.triangles.flat();
    const middle = points
      .reduce((sum, point) => [sum[0] + point[0], sum[1] + point[1], 0], [0, 0, 0])
      .map((value) => value / points.length);
    const away = [middle[0] - centre[0], middle[1] - centre[1], 0];
    if (dot(away, face.polygon.normal) < 0) inward++;
    else outward++;
  }
  const flipWalls = !trustOrientation && inward > outward;
  for (const { semantic, polygon } of faces) {
    const flip =
      semantic === 'roof'
        ? polygon.normal[2] < 0
        : semantic === 'ground'
          ? polygon.normal[2] > 0
          : flipWalls;
    for (const [a, b, c] of polygon.triangles) result[semantic].push(flip ? [a, c, b] : [a, b, c]);
  }
  return result;
}

/** The unit normal of a triangle. */
export function triangleNormal([a, b, c]) {
  const n = cross(subtract(b, a), subtract(c, a));
  const l = length(n) || 1;
  return [n[0] / l, n[1] / l, n[2] / l];
}
