// Buildings of a PALM static driver (the NetCDF input that gives PALM its topography): the
// `buildings_3d` flags (a building cell per grid cell and layer) when the driver has them, else
// the `buildings_2d` heights, as blocks on the driver's grid (see maskSource: roofs merged into
// rectangles, walls where the height drops). Coordinates are the model's: the driver's cell
// faces from 0 plus its origin_x, origin_y and origin_z, so they join a PALM output dataset,
// whose grid origin comes from the same attributes.
import { InputError } from '../support/InputError.js';
import { openNetcdf } from '../formats/netcdf/netcdfFile.js';
import { gridMappingCrs } from '../formats/netcdf/cfGeoreference.js';
import { blocksFromHeights } from './maskSource.js';
import { fromGridFrame } from '../../src/shared/gridRotation.js';

export const name = 'palm-static';
export const describes = 'a PALM static driver (NetCDF with buildings_2d or buildings_3d)';

/** Whether a file is a PALM static driver: NetCDF with buildings_2d or buildings_3d. */
export async function detect(file) {
  try {
    const nc = await openNetcdf(file);
    const found = hasBuildings(nc);
    nc.close();
    return found;
  } catch {
    return false;
  }
}

/**
 * Whether an opened NetCDF file holds buildings this source reads (buildings_2d or buildings_3d):
 * what --buildings takes, asked also by --inspect of a file already open.
 */
export function hasBuildings(nc) {
  return nc.variables.has('buildings_2d') || nc.variables.has('buildings_3d');
}

export async function open(file) {
  const nc = await openNetcdf(file);
  try {
    const x = axis(nc, file, 'x');
    const y = axis(nc, file, 'y');
    const origin = ['origin_x', 'origin_y', 'origin_z'].map(
      (key) => Number(nc.attributes[key] ?? 0) || 0,
    );
    const columns = nc.variables.has('buildings_3d')
      ? heightsFrom3d(nc, file, x.count * y.count)
      : heightsFrom2d(nc, x.count * y.count);
    const { heights, overhangs, source } = columns;
    const rotation = Number(nc.attributes.rotation_angle ?? 0);
    const terrain = terrainRange(nc);
    const skipped = {};
    if (terrain.high > terrain.low)
      skipped[
        `columns on terrain zt from ${terrain.low} to ${terrain.high} m drawn on the lowest (terrain not drawn yet)`
      ] = 1;

    // the model's frame: x = 0 at the driver's first cell face, z = 0 on its lowest terrain (as
    // its output's origin_z says), turned by its rotation_angle about the origin onto the map
    const first = [x.first - x.spacing / 2, y.first - y.spacing / 2];
    const place = ([px, py, pz]) => {
      const local = [px + first[0], py + first[1]];
      const [east, north] = rotation ? fromGridFrame(local, rotation) : local;
      return [east + origin[0], north + origin[1], pz + origin[2] + terrain.low];
    };
    const corners = [
      [0, 0, 0],
      [x.count * x.spacing, 0, 0],
      [0, y.count * y.spacing, 0],
      [x.count * x.spacing, y.count * y.spacing, 0],
    ].map(place);
    const extremes = (axis, pick) => pick(...corners.map((corner) => corner[axis]));
    return {
      format: 'PALM static driver',
      crs: gridMappingCrs(nc, nc.variables.get(source)) ?? null,
      gridFrame: false,
      extent: [
        extremes(0, Math.min),
        extremes(1, Math.min),
        corners[0][2],
        extremes(0, Math.max),
        extremes(1, Math.max),
        corners[0][2],
      ],
      skipped,
      choice:
        `blocks from ${source} on ${x.count}×${y.count} cells of ${x.spacing}×${y.spacing} m` +
        (overhangs > 0 ? `, with ${overhangs} cells above open air (overhangs)` : ''),
      async *buildings() {
        const spacing = [x.spacing, y.spacing, 1];
        const blocks = blocksFromHeights(heights, x.count, y.count, spacing);
        if (overhangs > 0) blocks.push(overhangFaces(columns, x.count, y.count, spacing));
        for (const block of blocks) {
          for (const surface of block.surfaces)
            surface.rings = surface.rings.map((ring) => ring.map(place));
          yield block;
        }
      },
    };
  } finally {
    nc.close();
  }
}

/** The lowest and highest terrain height (zt) of the driver, 0 without one. */
function terrainRange(nc) {
  const variable = nc.variables.get('zt');
  if (!variable) return { low: 0, high: 0 };
  const fill = Number(variable.attributes._FillValue ?? -9999);
  let low = Infinity;
  let high = -Infinity;
  for (const value of nc.read('zt')) {
    if (value === fill || !Number.isFinite(value)) continue;
    low = Math.min(low, value);
    high = Math.max(high, value);
  }
  return Number.isFinite(low) ? { low, high } : { low: 0, high: 0 };
}

/** A regular horizontal coordinate of the driver: first centre, spacing, count. */
function axis(nc, file, name) {
  const variable = nc.variables.get(name);
  if (!variable || variable.dimensions.length !== 1)
    throw new InputError(`${file}: a PALM static driver needs the coordinate variable "${name}"`);
  const values = Array.from(nc.read(name), Number);
  const spacing = values.length > 1 ? values[1] - values[0] : 1;
  const regular = values.every(
    (value, n) => Math.abs(value - (values[0] + n * spacing)) <= 1e-3 * spacing,
  );
  if (!(spacing > 0) || !regular)
    throw new InputError(`${file}: "${name}" is not evenly spaced; PALM grids are`);
  return { first: values[0], spacing, count: values.length };
}

/** Roof heights (metres above origin_z) from buildings_2d; the fill value is no building. */
function heightsFrom2d(nc, cells) {
  const variable = nc.variables.get('buildings_2d');
  const fill = Number(variable.attributes._FillValue ?? -9999);
  const raw = nc.read('buildings_2d');
  const heights = new Float64Array(cells);
  for (let n = 0; n < cells; n++) heights[n] = raw[n] === fill || !(raw[n] > 0) ? 0 : raw[n];
  return { heights, overhangs: 0, source: 'buildings_2d' };
}

/**
 * Roof heights from the buildings_3d flags on z (z = 0 is the surface level, below the first
 * layer): the top face of each column's building cells standing on the ground; flagged cells
 * above open air are counted.
 */
function heightsFrom3d(nc, file, cells) {
  const z = Array.from(nc.read('z'), Number);
  const flags = nc.read('buildings_3d');
  if (flags.length !== z.length * cells)
    throw new InputError(`${file}: buildings_3d is not on (z, y, x) of the driver's grid`);
  const first = z[0] <= 0 ? 1 : 0;
  // layer k spans halfway to its neighbours' centres (the top one as far above as below)
  const top = (k) => (k + 1 < z.length ? (z[k] + z[k + 1]) / 2 : z[k] + (z[k] - z[k - 1]) / 2);
  const bottom = (k) => (k > first ? top(k - 1) : 0);
  const heights = new Float64Array(cells);
  const solid = new Uint8Array(flags.length);
  const overhangCells = [];
  for (let n = 0; n < cells; n++) {
    let k = first;
    while (k < z.length && flags[n + cells * k] === 1) solid[n + cells * k++] = 1;
    heights[n] = k > first ? top(k - 1) : 0;
    for (let above = k + 1; above < z.length; above++)
      if (flags[n + cells * above] === 1) {
        solid[n + cells * above] = 1;
        overhangCells.push([n, above]);
      }
  }
  return {
    heights,
    overhangs: overhangCells.length,
    overhangCells,
    solid,
    layers: { top, bottom, count: z.length },
    source: 'buildings_3d',
  };
}

/**
 * The six faces of a cell wound outward, each with the neighbour that covers it (di, dj, dk):
 * a face is a ring of the cell's corners, numbered by bits (x1 for bit 0, y1 bit 1, z1 bit 2).
 */
const CELL_FACES = [
  { semantic: 'roof', corners: [4, 5, 7, 6], neighbour: [0, 0, 1] },
  { semantic: 'ground', corners: [0, 2, 3, 1], neighbour: [0, 0, -1] },
  { semantic: 'wall', corners: [1, 3, 7, 5], neighbour: [1, 0, 0] },
  { semantic: 'wall', corners: [0, 4, 6, 2], neighbour: [-1, 0, 0] },
  { semantic: 'wall', corners: [2, 6, 7, 3], neighbour: [0, 1, 0] },
  { semantic: 'wall', corners: [0, 1, 5, 4], neighbour: [0, -1, 0] },
];

/**
 * The building cells above open air (overhangs, bridges, arcades) as one building of cell faces:
 * each face of such a cell that borders no other building cell, wound outward (roof up, ground
 * down, walls aside).
 */
export function overhangFaces({ overhangCells, solid, layers }, nx, ny, [dx, dy]) {
  const cells = nx * ny;
  const isSolid = (i, j, k) =>
    i >= 0 &&
    j >= 0 &&
    i < nx &&
    j < ny &&
    k >= 0 &&
    k < layers.count &&
    solid[i + nx * j + cells * k] === 1;
  const surfaces = [];
  for (const [n, k] of overhangCells) {
    const i = n % nx;
    const j = (n - i) / nx;
    const x = [i * dx, (i + 1) * dx];
    const y = [j * dy, (j + 1) * dy];
    const z = [layers.bottom(k), layers.top(k)];
    for (const { semantic, corners, neighbour } of CELL_FACES) {
      const [di, dj, dk] = neighbour;
      if (isSolid(i + di, j + dj, k + dk)) continue;
      const ring = corners.map((corner) => [x[corner & 1], y[(corner >> 1) & 1], z[corner >> 2]]);
      surfaces.push({ semantic, rings: [ring] });
    }
  }
  return {
    id: 'overhangs',
    height: Math.max(...overhangCells.map(([, k]) => layers.top(k))),
    surfaces,
    oriented: true,
  };
}
