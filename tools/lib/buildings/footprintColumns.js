// The grid columns a footprint stands on: those whose cell centre lies inside its outline and
// outside its holes. Shared by the sample generator (which makes its mask so) and the converter
// (which checks that buildings hide a volume's missing voxels).
import { insideRing } from './buildingGeometry.js';

/**
 * Calls visit(i, j) for every column of `grid` ({ dimensions, spacing }, coordinates in metres
 * from its corner) whose centre lies inside the footprint [outer, ...holes] (even-odd rule).
 */
export function footprintColumns(rings, { dimensions, spacing }, visit) {
  const [nx, ny] = dimensions;
  const [dx, dy] = spacing;
  const xs = rings[0].map((point) => point[0]);
  const ys = rings[0].map((point) => point[1]);
  const i0 = Math.max(0, Math.floor(Math.min(...xs) / dx));
  const i1 = Math.min(nx - 1, Math.ceil(Math.max(...xs) / dx));
  const j0 = Math.max(0, Math.floor(Math.min(...ys) / dy));
  const j1 = Math.min(ny - 1, Math.ceil(Math.max(...ys) / dy));
  for (let j = j0; j <= j1; j++) {
    for (let i = i0; i <= i1; i++) {
      const x = (i + 0.5) * dx;
      const y = (j + 0.5) * dy;
      let inside = false;
      for (const ring of rings) if (insideRing(ring, x, y)) inside = !inside;
      if (inside) visit(i, j);
    }
  }
}
