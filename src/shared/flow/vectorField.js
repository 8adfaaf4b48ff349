// A wind field on the voxel grid for streamline integration: components in m/s per voxel, a
// validity mask (buildings and other missing voxels are invalid), sampled trilinearly between
// voxel centres (voxel (i, j, k) spans [i, i + 1] × [j, j + 1] × [k, k + 1], its centre at
// + 0.5, as the renderer samples). Velocities come back in voxels per second, so that integrating
// in voxel space respects anisotropic spacing (4 m cells, 1 m layers).
import { decodeValue, MISSING_CODE } from '../valueEncoding.js';
import { metresPerLayer } from '../levels.js';

export class VectorField {
  /**
   * @param {number[]} dimensions [nx, ny, nz]
   * @param {number[]} spacing metres per voxel [dx, dy, dz]
   * @param {Float32Array[]} components [u, v, w] in m/s, x fastest, then y, then z
   * @param {Uint8Array} valid 1 where the voxel has a value
   * @param {number[] | null} levels uneven layers: their centres in metres above the bottom
   *   (src/shared/levels.js); voxel z is then the layer coordinate
   */
  constructor(dimensions, spacing, components, valid, levels = null) {
    this.dimensions = dimensions;
    this.spacing = spacing;
    this.levels = levels?.length === dimensions[2] ? levels : null;
    this.components = components;
    this.valid = valid;
    let fastest = 0;
    for (let n = 0; n < valid.length; n++) {
      if (!valid[n]) continue;
      const speed = Math.hypot(components[0][n], components[1][n], components[2][n]);
      if (speed > fastest) fastest = speed;
    }
    this.maxSpeed = fastest;
  }

  /** Whether a point (voxel coordinates) is inside the grid. */
  inside([x, y, z]) {
    const [nx, ny, nz] = this.dimensions;
    return x >= 0 && y >= 0 && z >= 0 && x <= nx && y <= ny && z <= nz;
  }

  /**
   * The velocity at a point in voxels per second, and in m/s: { voxels: [..], metres: [..] };
   * null outside the grid or where fewer than half of the neighbouring voxels are valid (in a
   * building, or at its wall).
   */
  sample(point) {
    if (!this.inside(point)) return null;
    const [nx, ny, nz] = this.dimensions;
    const clampIndex = (value, n) => Math.min(n - 1, Math.max(0, value));
    const cx = point[0] - 0.5;
    const cy = point[1] - 0.5;
    const cz = point[2] - 0.5;
    const x0 = Math.floor(cx);
    const y0 = Math.floor(cy);
    const z0 = Math.floor(cz);
    const fx = cx - x0;
    const fy = cy - y0;
    const fz = cz - z0;
    let weight = 0;
    let u = 0;
    let v = 0;
    let w = 0;
    for (let dz = 0; dz < 2; dz++) {
      const k = clampIndex(z0 + dz, nz);
      const wz = dz ? fz : 1 - fz;
      for (let dy = 0; dy < 2; dy++) {
        const j = clampIndex(y0 + dy, ny);
        const wy = dy ? fy : 1 - fy;
        for (let dx = 0; dx < 2; dx++) {
          const i = clampIndex(x0 + dx, nx);
          const n = i + nx * (j + ny * k);
          if (!this.valid[n]) continue;
          const c = (dx ? fx : 1 - fx) * wy * wz;
          weight += c;
          u += c * this.components[0][n];
          v += c * this.components[1][n];
          w += c * this.components[2][n];
        }
      }
    }
    if (weight < 0.5) return null;
    const metres = [u / weight, v / weight, w / weight];
    const dz = this.levels ? metresPerLayer(this.levels, point[2]) : this.spacing[2];
    return {
      metres,
      voxels: [metres[0] / this.spacing[0], metres[1] / this.spacing[1], metres[2] / dz],
    };
  }
}

/**
 * The field of an rgb8 wind atlas (the dataset contract: R, G, B each code one component over
 * `range`; 0, 0, 0 is missing) from its RGBA pixels and layout.
 */
export function vectorFieldFromAtlas(
  rgba,
  layout,
  range,
  spacing,
  dimensions = null,
  levels = null,
) {
  const nx = dimensions?.[0] ?? layout.tileWidth ?? layout.width / layout.slicesOverX;
  const ny = dimensions?.[1] ?? layout.tileHeight ?? layout.height / layout.slicesOverY;
  const nz = dimensions?.[2] ?? layout.numberOfSlices;
  const count = nx * ny * nz;
  const components = [0, 1, 2].map(() => new Float32Array(count));
  const valid = new Uint8Array(count);
  const table = Array.from({ length: 256 }, (_, code) => decodeValue(code, range));
  const imageWidth = layout.width;
  for (let k = 0; k < nz; k++) {
    const column = (k % layout.slicesOverX) * nx;
    const row = Math.floor(k / layout.slicesOverX) * ny;
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const p = 4 * ((row + j) * imageWidth + column + i);
        const r = rgba[p];
        const g = rgba[p + 1];
        const b = rgba[p + 2];
        const n = i + nx * (j + ny * k);
        if (r === MISSING_CODE && g === MISSING_CODE && b === MISSING_CODE) continue;
        valid[n] = 1;
        components[0][n] = table[r];
        components[1][n] = table[g];
        components[2][n] = table[b];
      }
  }
  return new VectorField([nx, ny, nz], spacing, components, valid, levels);
}
