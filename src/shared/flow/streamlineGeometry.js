// Streamlines as drawable geometry: colour by speed, and either an X3D IndexedLineSet (the
// offline files the converter writes, one per frame, as the seed paper inlined) or tubes (wide
// lines for WebGL, which draws 1-pixel lines only). Positions come from a function mapping voxel
// coordinates to the frame of the geometry.
import { viridis } from '../colorMap.js';
import { cross, dot, normalise, scale, subtract } from '../vector3.js';

/** RGB (0..1) of a speed on the colour map over [low, high]. */
export function speedColour(speed, [low, high]) {
  return viridis(high > low ? (speed - low) / (high - low) : 0.5).map((c) => c / 255);
}

/** The 2nd and 98th percentiles of the speeds on the lines: a colour range robust to outliers. */
export function speedRange(lines) {
  const speeds = lines.flatMap((line) => line.speeds).sort((a, b) => a - b);
  if (speeds.length === 0) return [0, 1];
  const at = (q) => speeds[Math.min(speeds.length - 1, Math.floor(q * speeds.length))];
  return at(0.02) < at(0.98) ? [at(0.02), at(0.98)] : [speeds[0], speeds.at(-1) + 1e-6];
}

const round = (value) => Number(value.toFixed(3));

/**
 * One X3D document with the lines as an IndexedLineSet coloured per vertex.
 * @param {object[]} lines as placeStreamlines gives them
 * @param {(point: number[]) => number[]} toFrame voxel coordinates to the file's frame
 * @param {number[]} range speeds at the two ends of the colour map
 * @param {object} info written as metadata (frame, units, …)
 */
export function lineSetX3d(lines, toFrame, range, info = {}) {
  const points = [];
  const colours = [];
  const index = [];
  let next = 0;
  for (const line of lines) {
    for (let n = 0; n < line.points.length; n++) {
      points.push(toFrame(line.points[n]).map(round).join(' '));
      colours.push(speedColour(line.speeds[n], range).map(round).join(' '));
      index.push(next++);
    }
    index.push(-1);
  }
  const meta = Object.entries({ ...info, lines: lines.length, speedRange: range.join(' ') })
    .map(
      ([name, value]) =>
        `<meta name='canyon:${name}' content='${String(value).replace(/['&<]/g, '')}'/>`,
    )
    .join('\n');
  return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Interchange' version='3.3'>
<head>
${meta}
</head>
<Scene>
<Shape>
<IndexedLineSet colorPerVertex='true' coordIndex='${index.join(' ')}'>
<Coordinate point='${points.join(', ')}'/>
<Color color='${colours.join(', ')}'/>
</IndexedLineSet>
</Shape>
</Scene>
</X3D>
`;
}

/** The most vertices one mesh may index: x3dom draws with 16-bit indices. */
export const MAX_MESH_VERTICES = 65535;

/**
 * Tubes around the lines, as meshes of at most MAX_MESH_VERTICES vertices each (x3dom indexes
 * with 16 bits): [{ positions, normals, colours (Float32Array, 3 per vertex), indices
 * (Uint32Array, triangles) }]. radius in the frame's units; sides around each tube.
 */
export function tubeMesh(lines, toFrame, range, { radius = 1, sides = 6 } = {}) {
  // lines longer than one mesh holds are cut (sharing the cut point) into pieces that fit
  const longest = Math.floor(MAX_MESH_VERTICES / sides);
  const pieces = [];
  for (const line of lines) {
    if (line.points.length < 2) continue;
    for (let start = 0; start < line.points.length - 1; start += longest - 1)
      pieces.push({
        points: line.points.slice(start, start + longest),
        speeds: line.speeds.slice(start, start + longest),
      });
  }
  const meshes = [];
  for (let first = 0; first < pieces.length;) {
    let vertices = 0;
    let last = first;
    while (
      last < pieces.length &&
      vertices + pieces[last].points.length * sides <= MAX_MESH_VERTICES
    )
      vertices += pieces[last++].points.length * sides;
    meshes.push(tubes(pieces.slice(first, last), toFrame, range, radius, sides));
    first = last;
  }
  return meshes;
}

function tubes(lines, toFrame, range, radius, sides) {
  let vertices = 0;
  let triangles = 0;
  for (const line of lines) {
    vertices += line.points.length * sides;
    triangles += (line.points.length - 1) * sides * 2;
  }
  const positions = new Float32Array(vertices * 3);
  const normals = new Float32Array(vertices * 3);
  const colours = new Float32Array(vertices * 3);
  const indices = new Uint32Array(triangles * 3);
  let v = 0;
  let t = 0;
  for (const line of lines) {
    const count = line.points.length;
    const points = line.points.map(toFrame);
    const first = v;
    let previousNormal = null;
    let previousTangent = [1, 0, 0];
    for (let n = 0; n < count; n++) {
      const a = points[Math.max(0, n - 1)];
      const b = points[Math.min(count - 1, n + 1)];
      let tangent = normalise([b[0] - a[0], b[1] - a[1], b[2] - a[2]]);
      // (a line folding back on itself has no tangent there: keep the last one)
      if (!Number.isFinite(tangent[0])) tangent = previousTangent;
      previousTangent = tangent;
      // a frame carried along the line (parallel transport), so the tube does not twist
      let normal = previousNormal ?? perpendicular(tangent);
      normal = normalise(subtract(normal, scale(tangent, dot(normal, tangent))));
      if (!Number.isFinite(normal[0])) normal = perpendicular(tangent);
      previousNormal = normal;
      const binormal = cross(tangent, normal);
      const colour = speedColour(line.speeds[n], range);
      for (let s = 0; s < sides; s++) {
        const angle = (2 * Math.PI * s) / sides;
        const direction = [0, 1, 2].map(
          (axis) => Math.cos(angle) * normal[axis] + Math.sin(angle) * binormal[axis],
        );
        for (let axis = 0; axis < 3; axis++) {
          positions[3 * v + axis] = points[n][axis] + radius * direction[axis];
          normals[3 * v + axis] = direction[axis];
          colours[3 * v + axis] = colour[axis];
        }
        v++;
      }
    }
    for (let n = 0; n + 1 < count; n++)
      for (let s = 0; s < sides; s++) {
        const a = first + n * sides + s;
        const b = first + n * sides + ((s + 1) % sides);
        const c = a + sides;
        const d = b + sides;
        indices.set([a, b, d, a, d, c], t);
        t += 6;
      }
  }
  return { positions, normals, colours, indices };
}

const perpendicular = (t) =>
  normalise(Math.abs(t[2]) < 0.9 ? cross(t, [0, 0, 1]) : cross(t, [1, 0, 0]));
