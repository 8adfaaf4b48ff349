// Reads back the buildings.x3d the converter writes: per Shape its surface kind, the building
// ids, heights and first triangles of its metadata, whether it is solid, and its mesh.
import fs from 'node:fs';

const numbers = (text) => (text.trim() === '' ? [] : text.trim().split(/\s+/).map(Number));
const unescape = (text) =>
  text.replace(/&#(\d+);/g, (_, code) => String.fromCharCode(Number(code)));

export function readBuildingsX3d(file) {
  const text = fs.readFileSync(file, 'utf8');
  const shapes = [...text.matchAll(/<Shape DEF='(\w+)-\d+'>([\s\S]*?)<\/Shape>/g)].map(
    ([, semantic, body]) => {
      const attribute = (pattern) => unescape(pattern.exec(body)?.[1] ?? '');
      return {
        semantic,
        solid: attribute(/<IndexedTriangleSet solid='(\w+)'/) === 'true',
        ids: [...attribute(/<MetadataString name='id' value='([^']*)'/).matchAll(/"([^"]*)"/g)].map(
          (m) => m[1],
        ),
        heights: numbers(attribute(/<MetadataFloat name='height' value='([^']*)'/)),
        firstTriangle: numbers(attribute(/<MetadataInteger name='firstTriangle' value='([^']*)'/)),
        indices: numbers(attribute(/index='([^']*)'/)),
        positions: numbers(attribute(/<Coordinate point='([^']*)'/)),
        normals: numbers(attribute(/<Normal vector='([^']*)'/)),
      };
    },
  );
  const ids = new Set(shapes.flatMap((shape) => shape.ids));
  const heights = new Map();
  for (const shape of shapes) shape.ids.forEach((id, n) => heights.set(id, shape.heights[n]));
  return { text, shapes, ids, heights };
}

/** The triangles of a shape as [[x, y, z] × 3]. */
export function shapeTriangles(shape) {
  const point = (n) => [
    shape.positions[3 * n],
    shape.positions[3 * n + 1],
    shape.positions[3 * n + 2],
  ];
  const triangles = [];
  for (let n = 0; n < shape.indices.length; n += 3)
    triangles.push([
      point(shape.indices[n]),
      point(shape.indices[n + 1]),
      point(shape.indices[n + 2]),
    ]);
  return triangles;
}
