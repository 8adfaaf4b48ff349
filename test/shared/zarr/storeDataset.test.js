// A Zarr store written by others opened as a dataset (src/shared/zarr/storeDataset.js): a good
// xarray-like store becomes the dataset the contract accepts, and a hostile or odd one (a variable
// named like a property of every object, units that are no text, a decreasing coordinate, a
// spacing of 1e300) ends in one Error naming the store and the key, never in a TypeError. The
// stores are built in memory, Zarr v3 as xarray writes them (consolidated metadata, one chunk per
// array, no compressor), and read through a stubbed fetch.
import test from 'node:test';
import assert from 'node:assert/strict';
import { storeAsDataset } from '../../../src/shared/zarr/storeDataset.js';
import { zarrFrameVolume } from '../../../src/shared/zarr/zarrFrames.js';
import { variableFrames } from '../../../src/shared/dataset/frames.js';

const ORIGIN = 'http://stores.test';
const files = new Map();

const realFetch = globalThis.fetch;
test.before(() => {
  globalThis.fetch = async (url) => {
    const bytes = files.get(String(url));
    return bytes ? new Response(bytes) : new Response(null, { status: 404 });
  };
});
test.after(() => {
  globalThis.fetch = realFetch;
});

/**
 * Puts a Zarr v3 store named `name` into `files`; `arrays` maps each array's name (any text,
 * `__proto__` too) to { dimensions, shape, values, type, attributes }. Returns the store's URL.
 */
function putStore(name, arrays) {
  const store = `${ORIGIN}/${name}`;
  const metadata = [];
  for (const [path, array] of arrays) {
    const { dimensions, shape, values, type = 'float32', attributes = {} } = array;
    const meta = {
      zarr_format: 3,
      node_type: 'array',
      shape,
      data_type: type,
      chunk_grid: { name: 'regular', configuration: { chunk_shape: shape } },
      chunk_key_encoding: { name: 'default', configuration: { separator: '/' } },
      fill_value: 'NaN',
      codecs: [{ name: 'bytes', configuration: { endian: 'little' } }],
      attributes,
      dimension_names: dimensions,
    };
    metadata.push([path, meta]);
    const typed = type === 'float64' ? Float64Array.from(values) : Float32Array.from(values);
    files.set(`${store}/${path}/zarr.json`, new TextEncoder().encode(JSON.stringify(meta)));
    files.set(`${store}/${path}/c/${shape.map(() => 0).join('/')}`, new Uint8Array(typed.buffer));
  }
  // Object.fromEntries makes `__proto__` an own key, as JSON.parse reads it from a file
  const root = {
    zarr_format: 3,
    node_type: 'group',
    attributes: {},
    consolidated_metadata: { kind: 'inline', must_understand: false, metadata: {} },
  };
  root.consolidated_metadata.metadata = Object.fromEntries(metadata);
  files.set(`${store}/zarr.json`, new TextEncoder().encode(JSON.stringify(root)));
  return store;
}

/** A good store: theta (time, z, y, x) over x in m, y in km, uneven z, times in hours. */
function goodArrays({ theta = {}, x = {}, y = {}, z = {} } = {}) {
  const count = 2 * 3 * 2 * 3;
  return [
    [
      'theta',
      {
        dimensions: ['time', 'z', 'y', 'x'],
        shape: [2, 3, 2, 3],
        values: Array.from({ length: count }, (_, n) => 290 + n),
        attributes: { units: 'K', long_name: 'potential temperature' },
        ...theta,
      },
    ],
    ['time', { dimensions: ['time'], shape: [2], values: [0, 1], attributes: { units: 'hours' } }],
    ['z', { dimensions: ['z'], shape: [3], values: [1, 3, 7], attributes: { units: 'm' }, ...z }],
    ['y', { dimensions: ['y'], shape: [2], values: [1, 3], attributes: { units: 'km' }, ...y }],
    ['x', { dimensions: ['x'], shape: [3], values: [5, 15, 25], attributes: { units: 'm' }, ...x }],
  ];
}

/** Expects `storeAsDataset` of the store to fail with an Error (no TypeError) matching `pattern`. */
async function refused(store, pattern) {
  await assert.rejects(storeAsDataset(store), (error) => {
    assert.ok(!(error instanceof TypeError), `${error.name}: ${error.message}`);
    assert.ok(error.message.startsWith(store), `${error.message} names the store`);
    assert.match(error.message, pattern);
    return true;
  });
}

test('a good xarray-like store becomes a dataset the contract accepts', async () => {
  const store = putStore('good.zarr', goodArrays());
  const dataset = await storeAsDataset(store);
  assert.deepEqual(JSON.parse(JSON.stringify(dataset)), {
    format: 'canyon-dataset',
    version: 1,
    name: 'good.zarr',
    grid: {
      dimensions: [3, 2, 3],
      spacing: [10, 2000, 7 / 3],
      origin: [0, 0, 0],
      levels: [1, 3, 7],
    },
    times: [0, 3600],
    variables: {
      theta: {
        kind: 'scalar',
        units: 'K',
        longName: 'potential temperature',
        range: [290, 307],
        encoding: 'uint8',
        missing: 0,
      },
    },
    store: { path: '', format: 'foreign-zarr', levels: 1 },
  });
  assert.equal(Object.getPrototypeOf(dataset.variables), Object.prototype);
  // its frames are #NAME/T in the store, coded over the range
  assert.deepEqual(variableFrames(dataset, 'theta'), ['#theta/0', '#theta/1']);
  const { codes, dimensions } = await zarrFrameVolume(`${store}#theta/0`);
  assert.deepEqual(dimensions, [3, 2, 3]);
  assert.equal(codes[0], 1);
  // a range given by the address, and not one every object has
  const ranged = await storeAsDataset(store, { ranges: { theta: [280, 320] } });
  assert.deepEqual(ranged.variables.theta.range, [280, 320]);
});

test('a variable named like a property of every object is refused, naming it', async () => {
  for (const name of ['constructor', '__proto__', 'toString']) {
    const arrays = goodArrays();
    arrays.push([name, { ...arrays[0][1] }]);
    const store = putStore(`named-${name}.zarr`, arrays);
    await refused(store, new RegExp(`/${name}: a variable may not be named "${name}"`));
  }
});

test('attributes that are no text are refused, naming the variable and the attribute', async () => {
  const units = putStore(
    'units.zarr',
    goodArrays({ theta: { attributes: { units: { toString: 1 } } } }),
  );
  await refused(units, /\/theta: its attribute "units" must be a text; found \{"toString":1\}/);
  const longName = putStore('long.zarr', goodArrays({ theta: { attributes: { long_name: [1] } } }));
  await refused(longName, /\/theta: its attribute "long_name" must be a text/);
  const fill = putStore('fill.zarr', goodArrays({ theta: { attributes: { _FillValue: {} } } }));
  await refused(fill, /\/theta: its attribute "_FillValue" must be a number/);
  const xUnits = putStore('x-units.zarr', goodArrays({ x: { attributes: { units: { a: 1 } } } }));
  await refused(xUnits, /\/x: its attribute "units" must be a text/);
  // a coordinate's units that name a property of every object are no unit of length
  const proto = putStore(
    'x-proto.zarr',
    goodArrays({ x: { attributes: { units: 'constructor' } } }),
  );
  await refused(proto, /\/x is in "constructor", not metres/);
  // a number for units is taken as its text
  const number = putStore('number.zarr', goodArrays({ theta: { attributes: { units: 1 } } }));
  assert.equal((await storeAsDataset(number)).variables.theta.units, '1');
});

test('a decreasing coordinate is refused, naming it and saying what to do', async () => {
  const z = putStore('z-down.zarr', goodArrays({ z: { values: [20, 10, 0] } }));
  await refused(z, /\/z: the z coordinate decreases \(from 20 to 0 m\).*sortby\("z"\)/);
  const y = putStore('y-down.zarr', goodArrays({ y: { values: [3, 1] } }));
  await refused(y, /\/y: the y coordinate decreases/);
  const zigzag = putStore('z-zigzag.zarr', goodArrays({ z: { values: [1, 7, 3] } }));
  await refused(
    zigzag,
    /\/z: the z coordinate is not finite and strictly increasing \(3 at index 2\)/,
  );
  const x = putStore('x-uneven.zarr', goodArrays({ x: { values: [5, 15, 35] } }));
  await refused(x, /\/x: the coordinate is not regular/);
});

test('what the contract refuses (a spacing of 1e300) is refused with its message', async () => {
  const huge = putStore(
    'huge.zarr',
    goodArrays({ x: { values: [0, 1e300, 2e300], type: 'float64' } }),
  );
  await assert.rejects(storeAsDataset(huge), (error) => {
    assert.equal(error.name, 'DatasetError');
    assert.match(error.message, /^http:\/\/stores\.test\/huge\.zarr: "grid\.spacing" must be/);
    return true;
  });
  const times = putStore('times.zarr', goodArrays());
  files.set(`${times}/time/c/0`, new Uint8Array(Float32Array.from([1, 1]).buffer));
  await assert.rejects(storeAsDataset(times), /times\.zarr: "times\[1\]" must be more than/);
  const range = putStore('range.zarr', goodArrays());
  await assert.rejects(
    storeAsDataset(range, { ranges: { theta: [2, 1] } }),
    /range\.zarr: "variables\.theta\.range" must be \[low, high\]/,
  );
});

test('metadata not as xarray writes it still names the store', async () => {
  const store = `${ORIGIN}/odd.zarr`;
  const root = { zarr_format: 3, consolidated_metadata: { metadata: { theta: null, v: 5 } } };
  files.set(`${store}/zarr.json`, new TextEncoder().encode(JSON.stringify(root)));
  await refused(store, /no variable of three dimensions/);
  const shapes = { theta: { node_type: 'array', shape: 'zyx' } };
  files.set(
    `${store}/zarr.json`,
    new TextEncoder().encode(JSON.stringify({ consolidated_metadata: { metadata: shapes } })),
  );
  await refused(store, /no variable of three dimensions/);
});
