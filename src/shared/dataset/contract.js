// The dataset contract in code: what a dataset folder's dataset.json may hold, checked key by key.
// The converter validates what it writes, and the viewer, the slice view and the tools validate
// what they read before using any of it, so a damaged or hostile file ends in one message that
// names the key, never in a TypeError or in markup built from its strings. README.md beside this
// file documents every key; keep the two together.

export const DATASET_FORMAT = 'canyon-dataset';
export const DATASET_VERSION = 1;
export const DATASET_FILE = 'dataset.json';

/** The largest number of cells along one axis and in all: beyond these no GPU holds a frame. */
export const MAX_DIMENSION = 16384;
export const MAX_VOXELS = 2 ** 31;
/**
 * The largest length in metres a grid may span or be placed at (|origin|, spacing, dimensions ×
 * spacing, levels): 10⁸ m, more than twice the Earth's circumference, so that any grid on Earth
 * in any projection fits, and a value such as 1e300 (Infinity once a GPU's float32 holds it) is
 * refused.
 */
export const MAX_LENGTH = 1e8;

/** The store's format (`store.format`) and the coordinate arrays in each of its level groups. */
export const STORE_FORMAT = 'zarr-v3';
export const STORE_COORDINATES = ['t', 'z', 'y', 'x'];
/** `store.format` of a Zarr store written by others (xarray), opened as it is (storeDataset.js). */
export const FOREIGN_STORE_FORMAT = 'foreign-zarr';
/** `values.format`: the exact values of the scalars, a Zarr v3 store of float32 columns. */
export const VALUES_FORMAT = 'zarr-v3';

export class DatasetError extends Error {
  constructor(message) {
    super(message);
    this.name = 'DatasetError';
  }
}

/**
 * A dataset description named `name`, the one place its skeleton is made (the converter, the
 * difference, a foreign store, the scale benchmark): empty without `parts`, else with them in
 * the contract's order (format, version, name, grid, atlas, times, startTime, variables, then the
 * rest as given), so that the same dataset is always the same dataset.json.
 */
export function newDataset(name, parts = {}) {
  const { grid = null, atlas, times = [], startTime, variables = {}, ...rest } = parts;
  return {
    format: DATASET_FORMAT,
    version: DATASET_VERSION,
    name,
    grid,
    ...(atlas ? { atlas } : {}),
    times,
    ...(startTime ? { startTime } : {}),
    variables,
    ...rest,
  };
}

/** dataset.json's text for a dataset, validated first (throws DatasetError). */
export function datasetJsonText(dataset, source = DATASET_FILE) {
  validateDataset(dataset, source);
  return `${JSON.stringify(dataset, null, 2)}\n`;
}

/**
 * Checks a parsed dataset.json against the contract.
 * @param {unknown} dataset
 * @param {string} source where it came from, for the messages (a path or a URL)
 * @returns {object} the same dataset
 * @throws {DatasetError} naming the first key that is wrong, what it holds and what it must be
 */
export function validateDataset(dataset, source = DATASET_FILE) {
  const check = checker(source);
  check.that(isObject(dataset), '', 'a JSON object', dataset);
  check.that(dataset.format === DATASET_FORMAT, 'format', `"${DATASET_FORMAT}"`, dataset.format);
  check.that(
    dataset.version === DATASET_VERSION,
    'version',
    `${DATASET_VERSION} (this Canyon reads version ${DATASET_VERSION}; a newer converter wrote it?)`,
    dataset.version,
  );
  check.optional(dataset, 'name', (value, key) => check.string(value, key));
  const variables = dataset.variables ?? {};
  check.that(isObject(variables), 'variables', 'an object of variables', variables);
  const names = Object.keys(variables);
  const hasGrid = dataset.grid !== null && dataset.grid !== undefined;
  if (names.length > 0) {
    check.that(hasGrid, 'grid', 'a grid (the dataset has variables)', dataset.grid);
    validateGrid(check, dataset.grid);
    // a dataset whose frames are in the Zarr store alone (a grid too large for one atlas, or a
    // foreign store) has none
    const foreign = dataset.store?.format === FOREIGN_STORE_FORMAT;
    if (!foreign && (!dataset.store || names.some((name) => variables[name]?.frames !== undefined)))
      validateAtlas(check, dataset.atlas, dataset.grid);
  } else if (hasGrid) validateFrame(check, dataset.grid);
  const times = dataset.times ?? [];
  validateTimes(check, times);
  check.optional(dataset, 'startTime', (value, key) =>
    check.that(
      typeof value === 'string' && Number.isFinite(Date.parse(value)),
      key,
      'an ISO 8601 date',
      value,
    ),
  );
  const store = validateStore(check, dataset.store);
  const values = validateValues(check, dataset.values, dataset.grid, store);
  for (const name of names) validateVariable(check, name, variables[name], times.length, store);
  for (const name of names) validateVariableValues(check, name, variables[name], values);
  for (const name of names) validateDerived(check, name, variables, times.length);
  validateBuildings(check, dataset);
  validateStreamlines(check, dataset, times.length);
  check.optional(dataset, 'difference', (value, key) => {
    check.that(isObject(value), key, 'an object { a, b } naming the two datasets', value);
    check.string(value.a, `${key}.a`);
    check.string(value.b, `${key}.b`);
    check.optional(value, 'buildingsB', (file) => check.path(file, `${key}.buildingsB`));
  });
  check.optional(dataset, 'sources', (value, key) => {
    check.that(isObject(value), key, 'an object of texts', value);
    for (const [name, text] of Object.entries(value)) check.string(text, `${key}.${name}`);
  });
  return dataset;
}

/** The files a dataset names (relative paths): what Canyon wrote into its folder. */
export function datasetFiles(dataset) {
  const files = [DATASET_FILE];
  for (const variable of Object.values(dataset.variables ?? {}))
    files.push(...(variable.frames ?? []));
  // a foreign store is not Canyon's: none of its files are
  // one by one: a store has more files than a call can take as arguments
  if (dataset.store?.format === STORE_FORMAT)
    for (const file of storeFiles(dataset)) files.push(file);
  if (dataset.values) for (const file of valuesFiles(dataset)) files.push(file);
  if (dataset.buildings) files.push(dataset.buildings);
  files.push(...(dataset.streamlines ?? []));
  if (dataset.difference?.buildingsB) files.push(dataset.difference.buildingsB);
  return files;
}

/** The grid of a dataset without variables (buildings alone): its origin and CRS, maybe cells. */
function validateFrame(check, grid) {
  check.that(isObject(grid), 'grid', 'an object', grid);
  if (grid.dimensions !== null && grid.dimensions !== undefined) return validateGrid(check, grid);
  validateOrigin(check, grid.origin);
  check.optional(grid, 'crs', (value, key) => check.string(value, `grid.${key}`), true);
}

function validateOrigin(check, origin) {
  check.vector(
    origin,
    'grid.origin',
    3,
    (v) => Number.isFinite(v) && Math.abs(v) <= MAX_LENGTH,
    `finite numbers, at most ${MAX_LENGTH} (metres) from 0`,
  );
}

function validateGrid(check, grid) {
  check.that(isObject(grid), 'grid', 'an object', grid);
  const { dimensions, spacing, origin } = grid;
  check.vector(
    dimensions,
    'grid.dimensions',
    3,
    (n) => Number.isInteger(n) && n >= 1,
    'whole numbers ≥ 1',
  );
  dimensions.forEach((n, axis) =>
    check.that(
      n <= MAX_DIMENSION,
      `grid.dimensions[${axis}]`,
      `at most ${MAX_DIMENSION} cells (no GPU texture is larger; crop or subsample the grid)`,
      n,
    ),
  );
  check.that(
    dimensions[0] * dimensions[1] * dimensions[2] <= MAX_VOXELS,
    'grid.dimensions',
    `at most ${MAX_VOXELS} cells in all`,
    dimensions,
  );
  check.vector(
    spacing,
    'grid.spacing',
    3,
    (v) => Number.isFinite(v) && v > 0 && v <= MAX_LENGTH,
    `finite numbers > 0, at most ${MAX_LENGTH} (metres)`,
  );
  check.that(
    spacing.every((v, axis) => v * dimensions[axis] <= MAX_LENGTH),
    'grid.spacing',
    `at most ${MAX_LENGTH} m across the grid along each axis (dimensions × spacing)`,
    spacing,
  );
  validateOrigin(check, origin);
  check.optional(grid, 'crs', (value, key) => check.string(value, `grid.${key}`), true);
  check.optional(grid, 'levels', (value) => validateLevels(check, value, dimensions[2]), true);
  check.optional(grid, 'rotation', (value) =>
    check.that(
      Number.isFinite(value) && Math.abs(value) < 360,
      'grid.rotation',
      'degrees clockwise from north, between -360 and 360',
      value,
    ),
  );
}

/**
 * Level coordinates, one per layer, strictly monotonic: either a list of layer centres in metres
 * above the grid's bottom face (increasing upwards, the first > 0: src/shared/levels.js), which
 * the pages draw at their heights, or { values, units } as the file gave them (pressure falls
 * upwards), which they do not.
 */
function validateLevels(check, levels, layers) {
  const inMetres = Array.isArray(levels);
  const key = inMetres ? 'grid.levels' : 'grid.levels.values';
  const values = inMetres ? levels : levels?.values;
  const finite = inMetres ? (v) => Number.isFinite(v) && v <= MAX_LENGTH : Number.isFinite;
  const what = inMetres ? `numbers at most ${MAX_LENGTH} (metres)` : 'finite numbers';
  check.vector(values, key, layers, finite, `${what}, one per layer`);
  if (inMetres)
    check.that(values[0] > 0, `${key}[0]`, 'more than 0 (above the bottom face)', values[0]);
  const sign = inMetres || values.length < 2 ? 1 : Math.sign(values[1] - values[0]);
  for (let k = 1; k < values.length; k++)
    check.that(
      sign !== 0 && (values[k] - values[k - 1]) * sign > 0,
      `${key}[${k}]`,
      inMetres
        ? `more than ${values[k - 1]} (levels increase upwards)`
        : 'strictly monotonic levels',
      values[k],
    );
  if (!inMetres)
    check.optional(levels, 'units', (value) => check.string(value, 'grid.levels.units'), true);
}

function validateAtlas(check, atlas, grid) {
  check.that(isObject(atlas), 'atlas', 'an object (the variables need it)', atlas);
  const whole = (value, key) =>
    check.that(Number.isInteger(value) && value >= 1, `atlas.${key}`, 'a whole number ≥ 1', value);
  for (const key of [
    'numberOfSlices',
    'slicesOverX',
    'slicesOverY',
    'tileWidth',
    'tileHeight',
    'width',
    'height',
  ])
    whole(atlas[key], key);
  const [nx, ny, nz] = grid.dimensions;
  const expect = (key, value, why) =>
    check.that(atlas[key] === value, `atlas.${key}`, `${value} (${why})`, atlas[key]);
  expect('numberOfSlices', nz, 'grid.dimensions[2]');
  expect('tileWidth', nx, 'grid.dimensions[0]');
  expect('tileHeight', ny, 'grid.dimensions[1]');
  expect('width', atlas.slicesOverX * nx, 'slicesOverX × tileWidth');
  expect('height', atlas.slicesOverY * ny, 'slicesOverY × tileHeight');
  check.that(
    atlas.slicesOverX * atlas.slicesOverY >= nz,
    'atlas.slicesOverY',
    `enough rows of tiles for ${nz} slices`,
    atlas.slicesOverY,
  );
}

function validateTimes(check, times) {
  check.that(Array.isArray(times), 'times', 'a list of seconds', times);
  times.forEach((value, t) => {
    check.that(Number.isFinite(value), `times[${t}]`, 'a finite number of seconds', value);
    if (t > 0)
      check.that(
        value > times[t - 1],
        `times[${t}]`,
        `more than times[${t - 1}] = ${times[t - 1]} (times increase)`,
        value,
      );
  });
}

const ENCODINGS = { scalar: 'uint8', vector: 'rgb8' };

function validateVariable(check, name, variable, frameCount, store) {
  const key = `variables.${name}`;
  check.that(/^[A-Za-z_][\w-]*$/.test(name), key, 'a name of letters, digits, _ and -', name);
  // a name every object has (constructor, __proto__, toString) would be read as that elsewhere
  check.that(!(name in Object.prototype), key, 'a name no JavaScript object already has', name);
  check.that(isObject(variable), key, 'an object', variable);
  check.that(variable.kind in ENCODINGS, `${key}.kind`, '"scalar" or "vector"', variable.kind);
  check.that(
    variable.encoding === ENCODINGS[variable.kind],
    `${key}.encoding`,
    `"${ENCODINGS[variable.kind]}" for a ${variable.kind}`,
    variable.encoding,
  );
  check.vector(variable.range, `${key}.range`, 2, Number.isFinite, 'two finite numbers');
  check.that(
    variable.range[0] <= variable.range[1],
    `${key}.range`,
    '[low, high] with low ≤ high',
    variable.range,
  );
  check.optional(variable, 'units', (value, units) => check.string(value, `${key}.${units}`), true);
  check.optional(
    variable,
    'longName',
    (value, field) => check.string(value, `${key}.${field}`),
    true,
  );
  if (variable.kind === 'vector') {
    check.that(
      Array.isArray(variable.components) &&
        variable.components.length >= 2 &&
        variable.components.length <= 3 &&
        variable.components.every((c) => typeof c === 'string'),
      `${key}.components`,
      'two or three names',
      variable.components,
    );
  }
  if (store?.format === FOREIGN_STORE_FORMAT) return validateForeignVariable(check, key, variable);
  if (store) validateStoreArrays(check, key, variable, store);
  if (store && variable.frames === undefined) return;
  check.that(
    Array.isArray(variable.frames),
    `${key}.frames`,
    'a list of PNG paths',
    variable.frames,
  );
  check.that(
    variable.frames.length === frameCount,
    `${key}.frames`,
    `${frameCount} frame(s), one per entry of times`,
    `${variable.frames.length} frame(s)`,
  );
  variable.frames.forEach((frame, t) => check.path(frame, `${key}.frames[${t}]`));
}

/** `store` (optional): the Zarr v3 store of the codes, bricked, with levels of detail. */
function validateStore(check, store) {
  if (store === undefined) return null;
  check.that(isObject(store), 'store', 'an object { path, format, brick, levels }', store);
  if (store.format === FOREIGN_STORE_FORMAT) return validateForeignStore(check, store);
  check.that(
    store.format === STORE_FORMAT,
    'store.format',
    `"${STORE_FORMAT}" (or "${FOREIGN_STORE_FORMAT}", a store written by others)`,
    store.format,
  );
  check.path(store.path, 'store.path');
  check.vector(
    store.brick,
    'store.brick',
    3,
    (n) => Number.isInteger(n) && n >= 1 && n <= 4096,
    'whole numbers from 1 to 4096 (voxels along z, y, x)',
  );
  check.that(
    Number.isInteger(store.levels) && store.levels >= 1 && store.levels <= 32,
    'store.levels',
    'a whole number from 1 to 32',
    store.levels,
  );
  return store;
}

/**
 * A store written by others (xarray, zarr-python) opened as it is: the dataset's folder itself
 * (`path` ""), one level, no bricks; its variables' frames are `#NAME/T` in it.
 */
function validateForeignStore(check, store) {
  const where = "a foreign store is the dataset's folder itself";
  check.that(store.path === '', 'store.path', `"" (${where})`, store.path);
  check.that(store.levels === 1, 'store.levels', '1 (a foreign store has one level)', store.levels);
  return store;
}

/** A variable of a foreign store: a scalar, its frames in the store (no PNG, no arrays). */
function validateForeignVariable(check, key, variable) {
  check.that(
    variable.kind === 'scalar',
    `${key}.kind`,
    '"scalar" (a foreign store\'s variables are scalars)',
    variable.kind,
  );
  for (const field of ['frames', 'arrays', 'minmax'])
    check.that(
      variable[field] === undefined,
      `${key}.${field}`,
      "nothing (a foreign store's frames are #NAME/T in the store)",
      variable[field],
    );
}

/** A variable's `arrays` and `minmax` in the store: one path per level, inside the store. */
function validateStoreArrays(check, key, variable, store) {
  for (const field of ['arrays', 'minmax']) {
    const paths = variable[field];
    check.that(
      Array.isArray(paths) && paths.length === store.levels,
      `${key}.${field}`,
      `a list of ${store.levels} array path(s) in the store, one per level`,
      paths,
    );
    paths.forEach((file, level) => {
      check.path(file, `${key}.${field}[${level}]`);
      check.that(
        file.startsWith(`${store.path}/`),
        `${key}.${field}[${level}]`,
        `a path inside the store (${store.path}/…)`,
        file,
      );
    });
  }
}

/**
 * The files of the Zarr store a dataset names: the groups' and arrays' zarr.json, the coordinate
 * arrays (one chunk each) and every chunk the arrays may hold (a brick that is all missing has no
 * file: Zarr reads its fill value), so that a new conversion replaces all of an old store.
 */
function storeFiles({ store, grid, times, variables }) {
  const files = [`${store.path}/zarr.json`];
  const levels = storeLevelDimensions(grid.dimensions, store.levels);
  levels.forEach((_, level) => {
    files.push(`${store.path}/${level}/zarr.json`);
    for (const name of STORE_COORDINATES)
      files.push(`${store.path}/${level}/${name}/zarr.json`, `${store.path}/${level}/${name}/c/0`);
  });
  for (const variable of Object.values(variables ?? {})) {
    const component = variable.kind === 'vector' ? '0/' : '';
    levels.forEach((dimensions, level) => {
      const [bx, by, bz] = dimensions.map((n, axis) => Math.ceil(n / store.brick[2 - axis]));
      const { arrays, minmax } = variable;
      files.push(`${arrays[level]}/zarr.json`, `${minmax[level]}/zarr.json`);
      for (let t = 0; t < (times ?? []).length; t++) {
        files.push(`${minmax[level]}/c/${t}/${component}0/0/0/0`);
        for (let z = 0; z < bz; z++)
          for (let y = 0; y < by; y++)
            for (let x = 0; x < bx; x++)
              files.push(`${arrays[level]}/c/${t}/${component}${z}/${y}/${x}`);
      }
    });
  }
  return files;
}

/**
 * `values` (optional): the scalars' exact values as a Zarr v3 store in the folder, { path,
 * format, chunk }: chunk the chunk's edge along z, y, x, its z the grid's layers (a chunk holds
 * whole columns, so one read gives a profile). Not with a foreign store, whose arrays hold values.
 */
function validateValues(check, values, grid, store) {
  if (values === undefined) return null;
  check.that(isObject(values), 'values', 'an object { path, format, chunk }', values);
  check.that(
    store?.format !== FOREIGN_STORE_FORMAT,
    'values',
    'nothing with a foreign store (its arrays hold the values)',
    values,
  );
  check.that(values.format === VALUES_FORMAT, 'values.format', `"${VALUES_FORMAT}"`, values.format);
  check.path(values.path, 'values.path');
  check.that(
    values.path !== store?.path,
    'values.path',
    `a folder other than the store's (${store?.path})`,
    values.path,
  );
  check.vector(
    values.chunk,
    'values.chunk',
    3,
    (n) => Number.isInteger(n) && n >= 1 && n <= MAX_DIMENSION,
    'whole numbers ≥ 1 (voxels along z, y, x)',
  );
  const layers = grid?.dimensions?.[2];
  check.that(
    values.chunk[0] === layers,
    'values.chunk[0]',
    `${layers} (grid.dimensions[2]: a chunk holds whole columns)`,
    values.chunk[0],
  );
  return values;
}

/** A scalar's `values`: the path of its float32 array (t, z, y, x) inside the values store. */
function validateVariableValues(check, name, variable, values) {
  const key = `variables.${name}.values`;
  check.optional(variable, 'values', (file) => {
    check.that(values !== null, key, 'nothing (the dataset has no "values" store)', file);
    check.that(variable.kind === 'scalar', key, 'nothing on a vector (values are scalars)', file);
    check.path(file, key);
    check.that(
      file.startsWith(`${values.path}/`),
      key,
      `a path inside the values store (${values.path}/…)`,
      file,
    );
  });
}

/**
 * The files of the values store: its zarr.json, each array's and every chunk (t, 0, y, x) of it,
 * all written (a chunk of missing values too), so that a new conversion replaces them all.
 */
function valuesFiles({ values, grid, times, variables }) {
  const files = [`${values.path}/zarr.json`];
  const [nx, ny] = grid.dimensions;
  const [by, bx] = [Math.ceil(ny / values.chunk[1]), Math.ceil(nx / values.chunk[2])];
  for (const variable of Object.values(variables ?? {})) {
    if (!variable.values) continue;
    files.push(`${variable.values}/zarr.json`);
    for (let t = 0; t < (times ?? []).length; t++)
      for (let y = 0; y < by; y++)
        for (let x = 0; x < bx; x++) files.push(`${variable.values}/c/${t}/0/${y}/${x}`);
  }
  return files;
}

/** [nx, ny, nz] of each of `levels` levels of detail: the grid, then each half the one before. */
export function storeLevelDimensions(dimensions, levels) {
  const result = [dimensions];
  while (result.length < levels) result.push(result.at(-1).map((n) => Math.ceil(n / 2)));
  return result;
}

/** The quantities a scalar may be derived as from a vector variable of the same dataset. */
const DERIVED_QUANTITIES = ['speed'];
/** …and from another scalar of it: its level anomaly, its change from a frame. */
const SCALAR_QUANTITIES = ['level-anomaly', 'change'];

/**
 * `derivedFrom` (optional, scalars): what the converter computed the variable from (float values,
 * not codes): { vector, quantity } of a vector variable of the dataset (its speed), or
 * { variable, quantity[, frame] } of another scalar (its level anomaly, its change from `frame`).
 */
function validateDerived(check, name, variables, frameCount) {
  const key = `variables.${name}.derivedFrom`;
  check.optional(variables[name], 'derivedFrom', (value) => {
    check.that(
      isObject(value) && variables[name].kind === 'scalar',
      key,
      'an object { vector, quantity } or { variable, quantity } on a scalar variable',
      value,
    );
    if (Object.hasOwn(value, 'variable')) {
      validateScalarDerived(check, { key, name, value, variables, frameCount });
      return;
    }
    check.that(
      typeof value.vector === 'string' &&
        Object.hasOwn(variables, value.vector) &&
        variables[value.vector]?.kind === 'vector',
      `${key}.vector`,
      `the name of a vector variable of the dataset (${vectorNames(variables)})`,
      value.vector,
    );
    check.that(
      DERIVED_QUANTITIES.includes(value.quantity),
      `${key}.quantity`,
      DERIVED_QUANTITIES.map((quantity) => `"${quantity}"`).join(' or '),
      value.quantity,
    );
  });
}

/** { variable, quantity[, frame] }: another scalar of the dataset, and a frame of it for a change. */
function validateScalarDerived(check, { key, name, value, variables, frameCount }) {
  const scalars = Object.keys(variables).filter(
    (other) => other !== name && variables[other]?.kind === 'scalar',
  );
  check.that(
    typeof value.variable === 'string' && scalars.includes(value.variable),
    `${key}.variable`,
    `the name of another scalar variable of the dataset (${scalars.join(', ') || 'it has none'})`,
    value.variable,
  );
  check.that(
    SCALAR_QUANTITIES.includes(value.quantity),
    `${key}.quantity`,
    SCALAR_QUANTITIES.map((quantity) => `"${quantity}"`).join(' or '),
    value.quantity,
  );
  if (value.quantity === 'change')
    check.that(
      Number.isInteger(value.frame) && value.frame >= 0 && value.frame < frameCount,
      `${key}.frame`,
      `the frame the change is from, a whole number 0 … ${frameCount - 1}`,
      value.frame,
    );
  else
    check.that(
      value.frame === undefined,
      `${key}.frame`,
      'nothing (a change has one)',
      value.frame,
    );
}

function vectorNames(variables) {
  const names = Object.keys(variables).filter((name) => variables[name]?.kind === 'vector');
  return names.length > 0 ? names.join(', ') : 'it has none';
}

function validateBuildings(check, dataset) {
  check.optional(dataset, 'buildings', (value, key) => check.path(value, key));
  check.optional(dataset, 'buildingsExtent', (value, key) =>
    check.vector(value, key, 6, Number.isFinite, 'six finite numbers (min x, y, z, max x, y, z)'),
  );
  check.optional(dataset, 'buildingsCoverMissing', (value, key) =>
    check.that(typeof value === 'boolean', key, 'true or false', value),
  );
}

function validateStreamlines(check, dataset, frameCount) {
  check.optional(dataset, 'streamlines', (value, key) => {
    check.that(
      Array.isArray(value) && value.length === frameCount,
      key,
      `a list of ${frameCount} X3D file(s), one per frame`,
      value,
    );
    value.forEach((file, t) => check.path(file, `${key}[${t}]`));
  });
  check.optional(dataset, 'streamlineSpeedRange', (value, key) =>
    check.vector(value, key, 2, Number.isFinite, 'two finite numbers'),
  );
}

/**
 * A relative path inside the dataset folder: '/'-separated names, none empty, '.' or '..', no
 * scheme, no leading '/', no backslash, no control character, no '?' or '#' (which would end a
 * URL's path), no '%' (an escaped '..'), and none of the quotes and brackets of markup.
 */
export function isDatasetPath(value) {
  if (typeof value !== 'string' || value.length === 0 || value.length > 1024) return false;
  // eslint-disable-next-line no-control-regex
  if (/[\u0000-\u001f\u007f\\?#%:"'`<>]/.test(value)) return false;
  return value.split('/').every((part) => part !== '' && part !== '.' && part !== '..');
}

function checker(source) {
  const fail = (key, expected, found) => {
    throw new DatasetError(
      `${source}: ${key ? `"${key}"` : 'the file'} must be ${expected}; found ${describe(found)}`,
    );
  };
  const check = {
    that(condition, key, expected, found) {
      if (!condition) fail(key, expected, found);
    },
    string(value, key) {
      check.that(typeof value === 'string' && value.length <= 10000, key, 'a text', value);
    },
    vector(value, key, length, valid, what) {
      check.that(
        Array.isArray(value) && value.length === length && value.every(valid),
        key,
        `${length} ${what}`,
        value,
      );
    },
    path(value, key) {
      check.that(isDatasetPath(value), key, 'a relative path inside the dataset folder', value);
    },
    /** Runs `validate` on `object[key]` when it is there (and not null, when `nullable`). */
    optional(object, key, validate, nullable = false) {
      const value = object[key];
      if (value === undefined || (nullable && value === null)) return;
      validate(value, key);
    },
  };
  return check;
}

function isObject(value) {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** A short, printable account of a value: never raw markup or control bytes. */
function describe(value) {
  let text;
  try {
    text = value === undefined ? 'nothing' : JSON.stringify(value);
  } catch {
    text = String(value);
  }
  text ??= String(value);
  return text.length > 80 ? `${text.slice(0, 77)}…` : text;
}
