// Where a probed voxel is, in metres, as the probe's exports write it: its centre in the grid's
// frame (x east along the grid's rows, y along its columns, from the grid's origin corner; z
// above the grid's bottom face, at its layer's height when the layers are uneven), and the same
// point on the map, in the grid's CRS (the origin added, the grid's rotation undone).
import { layerCentre } from '../shared/levels.js';
import { fromGridFrame } from '../shared/gridRotation.js';

/**
 * The centre of voxel [i, j, k] in the grid's frame, metres from its origin corner.
 * @param {{ spacing: number[], levels?: number[] | object }} grid
 * @param {[number, number, number]} voxel
 * @returns {[number, number, number]}
 */
export function voxelCentre(grid, [i, j, k]) {
  return [(i + 0.5) * grid.spacing[0], (j + 0.5) * grid.spacing[1], layerCentre(grid, k)];
}

/**
 * A grid-frame point [x, y, z] on the map: [easting, northing, elevation] in the grid's CRS.
 * @param {{ origin?: number[], rotation?: number }} grid
 * @param {[number, number, number]} point
 * @returns {[number, number, number]}
 */
export function mapPosition(grid, [x, y, z]) {
  const origin = grid.origin ?? [0, 0, 0];
  const [east, north] = grid.rotation ? fromGridFrame([x, y], grid.rotation) : [x, y];
  return [origin[0] + east, origin[1] + north, origin[2] + z];
}
