import test from 'node:test';
import assert from 'node:assert/strict';
import {
  datasetFiles,
  datasetJsonText,
  isDatasetPath,
  newDataset,
  validateDataset,
} from '../../../src/shared/dataset/contract.js';

/** A small valid dataset: 4×3×2 cells, two frames of temperature and wind, buildings, lines. */
function valid() {
  return {
    format: 'canyon-dataset',
    version: 1,
    name: 'test',
    grid: { dimensions: [4, 3, 2], spacing: [2, 2, 1], origin: [0, 0, 0], crs: null },
    atlas: {
      numberOfSlices: 2,
      slicesOverX: 2,
      slicesOverY: 1,
      tileWidth: 4,
      tileHeight: 3,
      width: 8,
      height: 3,
    },
    times: [0, 30],
    startTime: '2019-03-06T10:00:00.000Z',
    variables: {
      temperature: {
        kind: 'scalar',
        units: 'K',
        range: [298, 313],
        encoding: 'uint8',
        missing: 0,
        frames: ['temperature/000.png', 'temperature/001.png'],
      },
      wind: {
        kind: 'vector',
        units: 'm/s',
        components: ['u', 'v', 'w'],
        range: [-5, 5],
        encoding: 'rgb8',
        missing: [0, 0, 0],
        frames: ['wind/000.png', 'wind/001.png'],
      },
    },
    buildings: 'buildings.x3d',
    buildingsExtent: [0, 0, 0, 8, 6, 2],
    buildingsCoverMissing: true,
    streamlines: ['streamlines/000.x3d', 'streamlines/001.x3d'],
    streamlineSpeedRange: [0, 4],
  };
}

/** `valid()` with one change made by `edit`, expected to fail naming `key`. */
function refused(edit, key) {
  const dataset = valid();
  edit(dataset);
  assert.throws(
    () => validateDataset(dataset, 'x/dataset.json'),
    (error) => {
      assert.equal(error.name, 'DatasetError');
      assert.ok(error.message.startsWith('x/dataset.json: '), error.message);
      assert.ok(error.message.includes(`"${key}"`), `${error.message} names ${key}`);
      return true;
    },
  );
}

test('a dataset as the converter writes it is valid, and names its files', () => {
  assert.equal(validateDataset(valid()).name, 'test');
  assert.deepEqual(datasetFiles(valid()), [
    'dataset.json',
    'temperature/000.png',
    'temperature/001.png',
    'wind/000.png',
    'wind/001.png',
    'buildings.x3d',
    'streamlines/000.x3d',
    'streamlines/001.x3d',
  ]);
  assert.match(datasetJsonText(valid()), /^\{\n {2}"format": "canyon-dataset"/);
  assert.doesNotThrow(() => validateDataset(newDataset('empty')));
  // buildings alone: a frame of reference without cells
  const buildingsOnly = {
    ...newDataset('b'),
    grid: { dimensions: null, spacing: null, origin: [440000, 4474000, 0], crs: 'EPSG:25830' },
    buildings: 'buildings.x3d',
  };
  assert.doesNotThrow(() => validateDataset(buildingsOnly));
});

test('markup smuggled into numbers or paths is refused, naming the key', () => {
  const payload = '25"></imagetextureatlas><img src=x onerror=alert(1)>';
  refused((d) => (d.atlas.numberOfSlices = payload), 'atlas.numberOfSlices');
  refused((d) => (d.atlas.slicesOverX = '5'), 'atlas.slicesOverX');
  refused((d) => (d.buildings = 'x"><img src=x onerror=alert(1)>'), 'buildings');
  refused(
    (d) => (d.variables.temperature.frames[1] = 'javascript:alert(1)'),
    'variables.temperature.frames[1]',
  );
  refused((d) => (d.streamlines[0] = '../../other/000.x3d'), 'streamlines[0]');
  refused((d) => (d.buildings = '/etc/passwd'), 'buildings');
  refused((d) => (d.buildings = 'https://evil.example/b.x3d'), 'buildings');
  refused((d) => (d.buildings = '%2e%2e/b.x3d'), 'buildings');
  refused((d) => (d.variables['a"b'] = d.variables.temperature), 'variables.a"b');
});

test('each rule of the contract is checked', () => {
  refused((d) => (d.format = 'other'), 'format');
  refused((d) => (d.version = 2), 'version');
  refused((d) => (d.grid.spacing = [2, 0, 1]), 'grid.spacing');
  refused((d) => (d.grid.spacing = [2, 2, Infinity]), 'grid.spacing');
  refused((d) => (d.grid.spacing = [2, 2, null]), 'grid.spacing');
  refused((d) => (d.grid.dimensions = [4, 3, 2.5]), 'grid.dimensions');
  refused((d) => (d.grid.dimensions[0] = 100000), 'grid.dimensions[0]');
  refused((d) => (d.grid.origin = [0, 0]), 'grid.origin');
  refused((d) => (d.grid.levels = [0.5, 0.4]), 'grid.levels[1]');
  refused((d) => (d.times = [0, 0]), 'times[1]');
  refused((d) => (d.times = [0, '30']), 'times[1]');
  refused((d) => (d.times = [0, 30, 60]), 'variables.temperature.frames');
  refused((d) => (d.startTime = 'yesterday'), 'startTime');
  refused((d) => (d.variables.temperature.range = [313, 298]), 'variables.temperature.range');
  refused((d) => (d.variables.temperature.range = [null, 313]), 'variables.temperature.range');
  refused((d) => (d.variables.temperature.kind = 'tensor'), 'variables.temperature.kind');
  refused((d) => (d.variables.wind.encoding = 'uint8'), 'variables.wind.encoding');
  refused((d) => (d.variables.wind.components = ['u']), 'variables.wind.components');
  refused((d) => (d.atlas.width = 9), 'atlas.width');
  refused((d) => (d.atlas.numberOfSlices = 3), 'atlas.numberOfSlices');
  refused((d) => delete d.atlas, 'atlas');
  refused((d) => (d.buildingsExtent = [0, 0, 0]), 'buildingsExtent');
  refused((d) => (d.buildingsCoverMissing = 'yes'), 'buildingsCoverMissing');
  refused((d) => (d.streamlines = ['streamlines/000.x3d']), 'streamlines');
  refused((d) => (d.name = { toString: null }), 'name');
  // a constant field's range may be a single value; pressure levels fall upwards
  assert.doesNotThrow(() => {
    const d = valid();
    d.variables.temperature.range = [300, 300];
    d.grid.levels = { values: [1000, 850], units: 'hPa' };
    validateDataset(d);
  });
});

test('paths inside the dataset folder', () => {
  for (const good of ['buildings.x3d', 'temperature/000.png', 'a b/c-d_e.png'])
    assert.ok(isDatasetPath(good), good);
  for (const bad of ['', '/a', 'a/../b', './a', 'a//b', 'a\\b', 'a?b', 'a#b', 'c:x', 'a\nb', 7])
    assert.ok(!isDatasetPath(bad), JSON.stringify(bad));
});

test('lengths are bounded: no spacing, origin or extent beyond MAX_LENGTH metres', () => {
  refused((d) => (d.grid.spacing = [1e300, 2, 1]), 'grid.spacing');
  refused((d) => (d.grid.spacing = [2, 5e7, 1]), 'grid.spacing');
  refused((d) => (d.grid.origin = [0, -1e300, 0]), 'grid.origin');
  refused((d) => (d.grid.levels = [0.5, 1e300]), 'grid.levels');
  // Web Mercator and southern UTM coordinates are well inside
  assert.doesNotThrow(() => {
    const d = valid();
    d.grid.origin = [-20037508, 10000000, 0];
    d.grid.spacing = [1e6, 1e6, 1];
    validateDataset(d);
  });
});

/** A store written by others, as src/shared/zarr/storeDataset.js describes it. */
function foreign() {
  const { atlas, buildings, streamlines, ...dataset } = valid();
  assert.ok(atlas && buildings && streamlines);
  delete dataset.buildingsExtent;
  delete dataset.buildingsCoverMissing;
  delete dataset.streamlineSpeedRange;
  const { frames, ...temperature } = dataset.variables.temperature;
  assert.ok(frames);
  dataset.variables = { temperature };
  dataset.store = { path: '', format: 'foreign-zarr', levels: 1 };
  return dataset;
}

test('a foreign store: the folder itself, one level, scalars with their frames in it', () => {
  assert.doesNotThrow(() => validateDataset(foreign()));
  assert.deepEqual(datasetFiles(foreign()), ['dataset.json']);
  const refusedForeign = (edit, key) => {
    const dataset = foreign();
    edit(dataset);
    assert.throws(
      () => validateDataset(dataset, 'x.zarr'),
      (error) => {
        assert.equal(error.name, 'DatasetError');
        assert.ok(error.message.startsWith('x.zarr: '), error.message);
        assert.ok(error.message.includes(`"${key}"`), `${error.message} names ${key}`);
        return true;
      },
    );
  };
  refusedForeign((d) => (d.store.path = 'store.zarr'), 'store.path');
  refusedForeign((d) => (d.store.levels = 2), 'store.levels');
  refusedForeign((d) => (d.store.format = 'zarr-v2'), 'store.format');
  refusedForeign(
    (d) => (d.variables.temperature.frames = ['a.png', 'b.png']),
    'variables.temperature.frames',
  );
  refusedForeign((d) => (d.variables.temperature.arrays = ['0/t']), 'variables.temperature.arrays');
  refusedForeign(
    (d) => (d.variables.temperature.units = { toString: 1 }),
    'variables.temperature.units',
  );
  refusedForeign((d) => (d.grid.spacing = [1e300, 1, 1]), 'grid.spacing');
  refusedForeign(
    (d) =>
      (d.variables.wind = {
        ...d.variables.temperature,
        kind: 'vector',
        encoding: 'rgb8',
        components: ['u', 'v'],
      }),
    'variables.wind.kind',
  );
});

/** `valid()` with the scalars' exact values (values.zarr), as the converter writes it. */
function withValues() {
  const dataset = valid();
  dataset.values = { path: 'values.zarr', format: 'zarr-v3', chunk: [2, 32, 32] };
  dataset.variables.temperature.values = 'values.zarr/temperature';
  return dataset;
}

test('values: the exact values of the scalars, their store, every chunk named', () => {
  assert.doesNotThrow(() => validateDataset(withValues()));
  assert.deepEqual(
    datasetFiles(withValues()).filter((file) => file.startsWith('values.zarr')),
    [
      'values.zarr/zarr.json',
      'values.zarr/temperature/zarr.json',
      'values.zarr/temperature/c/0/0/0/0',
      'values.zarr/temperature/c/1/0/0/0',
    ],
  );
  const refusedValues = (edit, key) => {
    const dataset = withValues();
    edit(dataset);
    assert.throws(
      () => validateDataset(dataset, 'x/dataset.json'),
      (error) => error.name === 'DatasetError' && error.message.includes(`"${key}"`),
      key,
    );
  };
  refusedValues((d) => (d.values.format = 'npy'), 'values.format');
  refusedValues((d) => (d.values.path = '../values.zarr'), 'values.path');
  refusedValues((d) => (d.values.chunk = [3, 32, 32]), 'values.chunk[0]');
  refusedValues((d) => (d.values.chunk = [2, 0, 32]), 'values.chunk');
  refusedValues((d) => (d.values = 'values.zarr'), 'values');
  refusedValues(
    (d) => (d.variables.temperature.values = 'elsewhere/temperature'),
    'variables.temperature.values',
  );
  refusedValues((d) => (d.variables.wind.values = 'values.zarr/wind'), 'variables.wind.values');
  refusedValues((d) => delete d.values, 'variables.temperature.values');
  // a foreign store's arrays hold its values: no store of them beside it
  const store = foreign();
  store.values = withValues().values;
  assert.throws(() => validateDataset(store), /"values" must be nothing with a foreign store/);
});
