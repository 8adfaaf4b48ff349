// The sample district: about 40 buildings on a street grid of a 1 km × 1 km domain (local metres
// from the grid's south-west corner), with courtyard blocks (a hole), L-shaped and two-part
// buildings, mid-rise blocks and a few towers, and the voxel mask they occupy.

import { footprintColumns } from '../buildings/geometry/footprintColumns.js';
import { seededRandom } from '../../src/shared/seededRandom.js';

const rectangle = (x0, y0, x1, y1) => [
  [x0, y0],
  [x1, y0],
  [x1, y1],
  [x0, y1],
];

/**
 * @param {{ size: number[], seed?: number }} options domain size in metres [x, y, z]
 * @returns {{ id: number, name: string, height: number, storeys: number, parts: number[][][][] }[]}
 *   parts: polygons, each [outline, ...holes], rings as [[x, y], ...] counter-clockwise
 */
export function generateDistrict({ size, seed = 20121 }) {
  const random = seededRandom(seed);
  const [width, depth, top] = size;
  const margin = 120; // open inflow fetch on every side
  const streets = 26;
  const columns = 7;
  const rows = 6;
  const plotWidth = (width - 2 * margin - (columns - 1) * streets) / columns;
  const plotDepth = (depth - 2 * margin - (rows - 1) * streets) / rows;
  const buildings = [];
  for (let row = 0; row < rows; row++) {
    for (let column = 0; column < columns; column++) {
      const x0 = margin + column * (plotWidth + streets);
      const y0 = margin + row * (plotDepth + streets);
      const x1 = x0 + plotWidth;
      const y1 = y0 + plotDepth;
      const centre =
        Math.hypot((x0 + x1) / 2 - width * 0.45, (y0 + y1) / 2 - depth * 0.5) / (width / 2);
      // taller towards the centre; lognormal spread, a few towers
      let height = 12 + 30 * Math.exp(-3 * centre * centre) * Math.exp(0.35 * gaussian(random));
      if (random() < 0.08) height = 55 + 25 * random();
      height = Math.min(Math.round(height), top - 16);
      const kind = random();
      const inset = 3 + 4 * random();
      let parts;
      if (kind < 0.2) {
        // a courtyard block
        const ring = rectangle(x0 + inset, y0 + inset, x1 - inset, y1 - inset);
        const court = rectangle(
          x0 + inset + 16,
          y0 + inset + 16,
          x1 - inset - 16,
          y1 - inset - 16,
        ).reverse();
        parts = [[ring, court]];
      } else if (kind < 0.4) {
        // an L-shaped building
        const wing = 18 + 6 * random();
        parts = [
          [
            [
              [x0 + inset, y0 + inset],
              [x1 - inset, y0 + inset],
              [x1 - inset, y0 + inset + wing],
              [x0 + inset + wing, y0 + inset + wing],
              [x0 + inset + wing, y1 - inset],
              [x0 + inset, y1 - inset],
            ],
          ],
        ];
      } else if (kind < 0.52) {
        // two buildings of one address (a multi-part record), a passage between them
        const middle = (x0 + x1) / 2;
        parts = [
          [rectangle(x0 + inset, y0 + inset, middle - 5, y1 - inset)],
          [rectangle(middle + 5, y0 + inset, x1 - inset, y1 - inset)],
        ];
      } else {
        const shrinkX = (plotWidth - 2 * inset) * (0.15 * random());
        const shrinkY = (plotDepth - 2 * inset) * (0.15 * random());
        parts = [[rectangle(x0 + inset + shrinkX, y0 + inset + shrinkY, x1 - inset, y1 - inset)]];
      }
      const id = buildings.length + 1;
      buildings.push({
        id,
        name: `Block ${String.fromCharCode(65 + row)}${column + 1}`,
        height,
        storeys: Math.max(1, Math.round(height / 3)),
        parts,
      });
    }
  }
  return buildings;
}

function gaussian(random) {
  return Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());
}

/**
 * The building mask: 1 where a cell centre lies inside a building (outline minus holes) below its
 * roof. Voxel order i + nx * (j + ny * k).
 */
export function rasterizeDistrict(buildings, grid) {
  const [nx, ny, nz] = grid.dimensions;
  const dz = grid.spacing[2];
  const mask = new Uint8Array(nx * ny * nz);
  const roof = new Float32Array(nx * ny);
  for (const building of buildings) {
    for (const polygon of building.parts) {
      footprintColumns(polygon, grid, (i, j) => {
        roof[i + nx * j] = Math.max(roof[i + nx * j], building.height);
      });
    }
  }
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const height = roof[i + nx * j];
      for (let k = 0; k < nz && (k + 0.5) * dz < height; k++) mask[i + nx * (j + ny * k)] = 1;
    }
  }
  return { mask, roof };
}
