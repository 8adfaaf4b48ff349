// The layout and metadata of a dataset's Zarr v3 store (src/shared/dataset/README.md, "store"):
//
//   store.zarr/zarr.json               group: OME-Zarr 0.5 `multiscales`, one per variable, and
//                                      Canyon's own attributes
//   store.zarr/<level>/zarr.json       a group per level of detail, 0 the grid, each next half
//   store.zarr/<level>/t|z|y|x         coordinates: seconds, and metres at the voxel centres
//   store.zarr/<level>/<variable>      the codes, uint8 (t, z, y, x), or (t, c, z, y, x) for a
//                                      vector (c its 3 components, before the space axes as
//                                      OME-Zarr orders them), in chunks of one frame × one brick
//   store.zarr/<level>/<variable>_minmax  per brick [min, max] of the valid codes,
//                                      (t[, c], bz, by, bx, bound), one chunk per frame
//
// A level is a group of its own so that xarray opens one as a Dataset (xr.open_zarr(store,
// group="0")): its arrays share their dimension sizes, which the levels of one variable do not.
import path from 'node:path';
import { arrayMetadata, groupMetadata, writeChunk, writeZarrJson } from './zarrJson.js';
import {
  STORE_COORDINATES,
  STORE_FORMAT,
  storeLevelDimensions,
} from '../../src/shared/dataset/contract.js';
import { FIRST_CODE, LAST_CODE, MISSING_CODE } from '../../src/shared/valueEncoding.js';
import { REDUCTION } from './levelReduction.js';

export const STORE_FOLDER = 'store.zarr';
/** The brick (chunk) edge in voxels, along z, y and x. */
export const BRICK = 64;
/** gzip's level for the chunks: 6 (zlib's default) packs codes well at a fair speed. */
export const GZIP_LEVEL = 6;

/** How many levels a grid gets: halved until it fits in one brick. */
export function storeLevelCount(dimensions, brick = BRICK) {
  let levels = 1;
  for (let size = dimensions; size.some((n) => n > brick); levels++)
    size = size.map((n) => Math.ceil(n / 2));
  return levels;
}

/** Names the store cannot give a variable (its coordinates, another's min/max array). */
export function storeNameClash(name, names) {
  if (STORE_COORDINATES.includes(name)) return `"${name}" names a coordinate of the store`;
  if (name.endsWith('_minmax') && names.includes(name.slice(0, -'_minmax'.length)))
    return `"${name}" names the brick ranges of ${name.slice(0, -'_minmax'.length)}`;
  return null;
}

/** The `store` key of dataset.json and each variable's `arrays` and `minmax` paths. */
export function storeKeys(dimensions, names) {
  const levels = storeLevelCount(dimensions);
  const at = (level, array) => `${STORE_FOLDER}/${level}/${array}`;
  return {
    store: { path: STORE_FOLDER, format: STORE_FORMAT, brick: [BRICK, BRICK, BRICK], levels },
    variables: Object.fromEntries(
      names.map((name) => [
        name,
        {
          arrays: Array.from({ length: levels }, (_, level) => at(level, name)),
          minmax: Array.from({ length: levels }, (_, level) => at(level, `${name}_minmax`)),
        },
      ]),
    ),
  };
}

/**
 * Writes every zarr.json of the store and its coordinate arrays into `folder` (the dataset's
 * folder being written); the workers then write the chunks (pyramidWriter.js).
 * @param {string} folder @param {object} dataset grid, times, startTime, variables and store
 */
export function writeStoreMetadata(folder, dataset) {
  const { store, grid, variables } = dataset;
  const root = path.join(folder, store.path);
  // every node's metadata also goes into the root's zarr.json (zarr-python's consolidated
  // metadata), so xarray opens a level without listing folders, which HTTP cannot
  const nodes = {};
  const put = (relative, metadata) => {
    nodes[relative] = metadata;
    writeZarrJson(path.join(root, relative), metadata);
  };
  const levels = storeLevelDimensions(grid.dimensions, store.levels);
  levels.forEach((size, level) => {
    put(String(level), groupMetadata({ 'canyon:level': level }));
    writeCoordinates(root, put, dataset, level, size);
    for (const [name, variable] of Object.entries(variables)) {
      const vector = variable.kind === 'vector';
      const frames = dataset.times.length;
      const [nx, ny, nz] = size;
      const bricks = [nz, ny, nx].map((n) => Math.ceil(n / BRICK));
      put(
        variable.arrays[level].slice(store.path.length + 1),
        arrayMetadata({
          shape: [frames, ...(vector ? [3] : []), nz, ny, nx],
          chunks: [1, ...(vector ? [3] : []), BRICK, BRICK, BRICK],
          dimensions: ['t', ...(vector ? ['c'] : []), 'z', 'y', 'x'],
          gzip: GZIP_LEVEL,
          attributes: cfAttributes(name, variable, level),
        }),
      );
      const shape = [frames, ...(vector ? [3] : []), ...bricks, 2];
      put(
        variable.minmax[level].slice(store.path.length + 1),
        arrayMetadata({
          shape,
          chunks: [1, ...shape.slice(1)],
          dimensions: ['t', ...(vector ? ['c'] : []), 'bz', 'by', 'bx', 'bound'],
          gzip: GZIP_LEVEL,
          attributes: {
            long_name: `${name}: smallest and largest valid code of each ${BRICK}³ brick ([0, 0]: all missing)`,
            'canyon:brick': [BRICK, BRICK, BRICK],
          },
        }),
      );
    }
  });
  writeRoot(root, dataset, nodes);
}

/** The root group last, with every other node's metadata inline. */
function writeRoot(root, dataset, nodes) {
  writeZarrJson(root, {
    ...groupMetadata(rootAttributes(dataset)),
    consolidated_metadata: { kind: 'inline', must_understand: false, metadata: nodes },
  });
}

/**
 * CF attributes of a variable's codes: xarray and netCDF tools decode them to values
 * (code × scale_factor + add_offset, as valueEncoding.js decodes) with 0 missing.
 */
function cfAttributes(name, variable, level) {
  const [low, high] = variable.range;
  const scale = (high - low) / (LAST_CODE - FIRST_CODE);
  return {
    ...(variable.units ? { units: variable.units } : {}),
    long_name: variable.longName ?? name,
    scale_factor: scale,
    add_offset: low - FIRST_CODE * scale,
    _FillValue: MISSING_CODE,
    valid_range: [FIRST_CODE, LAST_CODE],
    'canyon:kind': variable.kind,
    'canyon:range': variable.range,
    'canyon:level': level,
    'canyon:reduction': REDUCTION,
    ...(variable.components ? { 'canyon:components': variable.components } : {}),
    ...(variable.derivedFrom ? { 'canyon:derivedFrom': variable.derivedFrom } : {}),
  };
}

/** The root group's attributes: OME-Zarr 0.5 multiscales (one per variable) and Canyon's. */
function rootAttributes({ store, grid, times, startTime, variables }) {
  const [dx, dy, dz] = grid.spacing;
  const [ox, oy, oz] = grid.origin;
  const dt = times.length > 1 ? times[1] - times[0] : 1;
  const multiscales = Object.entries(variables).map(([name, variable]) => {
    const vector = variable.kind === 'vector';
    return {
      name,
      axes: [
        { name: 't', type: 'time', unit: 'second' },
        ...(vector ? [{ name: 'c', type: 'channel' }] : []),
        { name: 'z', type: 'space', unit: 'meter' },
        { name: 'y', type: 'space', unit: 'meter' },
        { name: 'x', type: 'space', unit: 'meter' },
      ],
      // voxel centres: a level-L voxel covers 2^L finer ones from the grid's corner (origin)
      datasets: variable.arrays.map((array, level) => {
        const f = 2 ** level;
        return {
          path: array.slice(store.path.length + 1),
          coordinateTransformations: [
            { type: 'scale', scale: [dt, ...(vector ? [1] : []), dz * f, dy * f, dx * f] },
            {
              type: 'translation',
              translation: [
                times[0] ?? 0,
                ...(vector ? [0] : []),
                oz + (dz * f) / 2,
                oy + (dy * f) / 2,
                ox + (dx * f) / 2,
              ],
            },
          ],
        };
      }),
      type: 'mean of the valid codes of each 2×2×2 block (see canyon:reduction)',
    };
  });
  return {
    ome: { version: '0.5', multiscales },
    canyon: {
      format: 'canyon-store',
      version: 1,
      brick: store.brick,
      levels: store.levels,
      reduction: REDUCTION,
      times,
      ...(startTime ? { startTime } : {}),
      grid: {
        dimensions: grid.dimensions,
        spacing: grid.spacing,
        origin: grid.origin,
        crs: grid.crs ?? null,
        ...(grid.rotation ? { rotation: grid.rotation } : {}),
      },
      // uneven layers have no OME scale: there z's scale is the mean thickness, and the z
      // coordinate arrays of each level hold the layers' true centres
      ...(grid.levels ? { levels: grid.levels } : {}),
    },
  };
}

/** The level's coordinate arrays, one uncompressed float64 chunk each. */
function writeCoordinates(root, put, { grid, times, startTime }, level, [nx, ny, nz]) {
  const f = 2 ** level;
  const centres = (n, origin, step) =>
    Array.from({ length: n }, (_, i) => origin + (i + 0.5) * f * step);
  const axes = {
    t: { values: times, units: 's', long_name: 'time after the first frame' },
    z: { values: zCentres(grid, level, nz), units: 'm', long_name: 'height of the voxel centres' },
    y: { values: centres(ny, grid.origin[1], grid.spacing[1]), units: 'm', long_name: 'y (north)' },
    x: { values: centres(nx, grid.origin[0], grid.spacing[0]), units: 'm', long_name: 'x (east)' },
  };
  for (const name of STORE_COORDINATES) {
    const { values, ...attributes } = axes[name];
    const relative = `${level}/${name}`;
    put(
      relative,
      arrayMetadata({
        shape: [values.length],
        chunks: [Math.max(1, values.length)],
        dimensions: [name],
        dataType: 'float64',
        attributes: {
          ...attributes,
          ...(name === 't' && startTime ? { start_time: startTime } : {}),
          ...(name !== 't' && grid.crs ? { crs: grid.crs } : {}),
        },
      }),
    );
    writeChunk(path.join(root, relative), [0], Buffer.from(new Float64Array(values).buffer));
  }
}

/** The z of each layer's centre at `level`: uneven layers' mean per block, else even steps. */
function zCentres(grid, level, nz) {
  const [, , dz] = grid.spacing;
  const oz = grid.origin[2];
  if (!Array.isArray(grid.levels))
    return Array.from({ length: nz }, (_, k) => oz + (k + 0.5) * 2 ** level * dz);
  let centres = grid.levels.map((height) => oz + height);
  for (let l = 0; l < level; l++)
    centres = Array.from({ length: Math.ceil(centres.length / 2) }, (_, k) =>
      2 * k + 1 < centres.length ? (centres[2 * k] + centres[2 * k + 1]) / 2 : centres[2 * k],
    );
  return centres;
}
