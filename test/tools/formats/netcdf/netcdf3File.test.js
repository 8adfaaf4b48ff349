import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { NetCDFReader } from 'netcdfjs';
import { openNetcdf } from '../../../../tools/formats/netcdf/netcdfFile.js';
import { writeNetcdf3 } from '../../../helpers/netcdf3Writer.js';
import { writeNetcdfFile } from '../../../helpers/netcdfRun.js';
import { temporaryFolder } from '../../../helpers/temporary.js';
import { sharedData } from '../../../helpers/sharedData.js';
import { runTool } from '../../../helpers/runTool.js';

const folder = temporaryFolder();
const REAL_FILES = [
  'netcdf/GFS_test.nc3.nc',
  'netcdf/met_em.d01.2005-08-28_12-00-00.nc',
  'palm/chem_3d.nc',
].map(sharedData);
const chem = sharedData('palm/chem_3d.nc');

/** The part of a C-order array with the axes in `fixed` held at one index (and dropped). */
function slice(data, shape, fixed) {
  const out = [];
  const index = shape.map(() => 0);
  for (let n = 0; n < data.length; n++) {
    if (index.every((value, axis) => !(axis in fixed) || fixed[axis] === value)) out.push(data[n]);
    for (let axis = shape.length - 1; axis >= 0; axis--) {
      if (++index[axis] < shape[axis]) break;
      index[axis] = 0;
    }
  }
  return out;
}

/**
 * An attribute or value as netcdfjs gives it, made comparable: netcdfjs reads bytes unsigned
 * (NC_BYTE is signed), byte attributes always as arrays, and text as Latin-1 with one NUL kept.
 */
function netcdfjsValue(value, type) {
  if (type === 'char') return Buffer.from(value, 'latin1').toString('utf8').replace(/\0+$/, '');
  if (type === 'byte') {
    const signed = [value].flat().map((byte) => (byte << 24) >> 24);
    return signed.length === 1 ? signed[0] : signed;
  }
  return value;
}

const write = (name, spec) => writeNetcdfFile(path.join(folder, name), spec);

for (const real of REAL_FILES) {
  test(
    `${path.basename(real.file)}: dimensions, attributes, types and every value as netcdfjs reads them`,
    { skip: real.skip },
    async () => {
      const reference = new NetCDFReader(fs.readFileSync(real.file));
      const nc = await openNetcdf(real.file);
      try {
        assert.equal(nc.format, 'netcdf-3');
        const record = reference.header.recordDimension;
        assert.deepEqual(
          [...nc.dimensions],
          reference.dimensions.map((d, id) => [d.name, id === record.id ? record.length : d.size]),
        );
        for (const attribute of reference.globalAttributes)
          assert.deepEqual(
            nc.attributes[attribute.name],
            netcdfjsValue(attribute.value, attribute.type),
            attribute.name,
          );
        assert.deepEqual(
          [...nc.variables.keys()],
          reference.variables.map((v) => v.name),
        );
        for (const variable of reference.variables) {
          const mine = nc.variables.get(variable.name);
          assert.equal(mine.type, variable.type, variable.name);
          assert.deepEqual(
            mine.dimensions,
            variable.dimensions.map((id) => reference.dimensions[id].name),
          );
          assert.deepEqual(
            Object.keys(mine.attributes),
            variable.attributes.map((a) => a.name),
          );
          for (const attribute of variable.attributes)
            assert.deepEqual(
              mine.attributes[attribute.name],
              netcdfjsValue(attribute.value, attribute.type),
              `${variable.name}.${attribute.name}`,
            );
          const values = nc.read(variable.name);
          const expected = reference.getDataVariable(variable.name);
          if (variable.type === 'char') {
            assert.equal(values.join(''), [expected].flat().join('').replace(/\0/g, ''));
            continue;
          }
          assert.equal(values.constructor.name, typedArrayOf(variable.type), variable.name);
          const flat = expected.flat(2).map((value) => netcdfjsValue(value, variable.type));
          assert.equal(values.length, flat.length, variable.name);
          for (let n = 0; n < flat.length; n++) {
            if (!Object.is(values[n], flat[n]))
              assert.fail(`${variable.name}[${n}]: ${values[n]}, netcdfjs ${flat[n]}`);
          }
        }
      } finally {
        nc.close();
      }
    },
  );
}

function typedArrayOf(type) {
  return (
    { byte: 'Int8Array', short: 'Int16Array', int: 'Int32Array' }[type] ??
    { float: 'Float32Array', double: 'Float64Array' }[type]
  );
}

test(
  'chem_3d.nc: every record of a record variable, and hyperslabs on other axes, are slices of the whole',
  { skip: chem.skip },
  async () => {
    const reference = new NetCDFReader(fs.readFileSync(chem.file));
    const nc = await openNetcdf(chem.file);
    try {
      const o3 = nc.variables.get('kc_O3');
      assert.deepEqual(o3.dimensions, ['time', 'zu_3d', 'y', 'x']);
      assert.equal(o3.shape[0], 11);
      const whole = Array.from(nc.read('kc_O3'));
      const records = reference.getDataVariable('kc_O3');
      for (let t = 0; t < o3.shape[0]; t++) {
        const frame = nc.read('kc_O3', { 0: t });
        assert.equal(
          frame.length,
          o3.shape.slice(1).reduce((a, b) => a * b),
        );
        assert.deepEqual(Array.from(frame), records[t], `record ${t}`);
      }
      for (const fixed of [{ 1: 3 }, { 0: 4, 2: 7 }, { 3: 24 }, { 0: 10, 1: 0, 2: 1, 3: 2 }, {}])
        assert.deepEqual(
          Array.from(nc.read('kc_O3', fixed)),
          slice(whole, o3.shape, fixed),
          JSON.stringify(fixed),
        );
      // a record coordinate (one value per record) and a fixed one
      assert.deepEqual(Array.from(nc.read('time', { 0: 2 })), [
        reference.getDataVariable('time')[2],
      ]);
      assert.deepEqual(Array.from(nc.read('x', { 0: 3 })), [reference.getDataVariable('x')[3]]);
    } finally {
      nc.close();
    }
  },
);

test(
  'one time step reads the bytes of that time step, not the file',
  { skip: chem.skip },
  async () => {
    const nc = await openNetcdf(chem.file);
    const readSync = fs.readSync;
    let bytes = 0;
    fs.readSync = (...args) => {
      const got = readSync(...args);
      bytes += got;
      return got;
    };
    try {
      const frame = nc.read('kc_O3', { 0: 5 });
      assert.equal(bytes, frame.byteLength);
    } finally {
      fs.readSync = readSync;
      nc.close();
    }
  },
);

/** Records of several types (padded to 4 bytes each), text and a 2-byte variable. */
function recordSpec(version) {
  const [nt, ny, nx] = [3, 2, 3];
  const cells = (t) => Array.from({ length: ny * nx }, (_, n) => 100 * t + n);
  return {
    version,
    dimensions: { Time: nt, DateStrLen: 19, y: ny, x: nx, odd: 3 },
    record: 'Time',
    attributes: { title: 'records ° test', scalars: { type: 'short', values: [-2] } },
    variables: [
      { name: 'x', dimensions: ['x'], type: 'float', data: [0.5, 1.5, 2.5] },
      {
        name: 'Times',
        dimensions: ['Time', 'DateStrLen'],
        type: 'char',
        data: Array.from({ length: nt }, (_, t) => `2018-07-19_1${t}:00:00`)
          .join('')
          .split(''),
      },
      {
        name: 'T',
        dimensions: ['Time', 'y', 'x'],
        type: 'float',
        attributes: { _FillValue: { type: 'float', values: [-9999] } },
        data: Array.from({ length: nt }, (_, t) => cells(t).map((v) => v + 0.25)).flat(),
      },
      {
        name: 'flags',
        dimensions: ['Time', 'odd'],
        type: 'byte',
        attributes: { valid_range: { type: 'byte', values: [-100, 100] } },
        data: [-1, 2, -3, 4, -5, 6, -7, 8, -9],
      },
      {
        name: 'counts',
        dimensions: ['Time', 'y', 'x'],
        type: 'short',
        data: Array.from({ length: nt }, (_, t) => cells(t).map((v) => 1 - v)).flat(),
      },
      { name: 'step', dimensions: ['Time'], type: 'double', data: [0, 60.5, 121] },
    ],
  };
}

for (const version of [1, 2, 5]) {
  test(`CDF-${version}: record variables of every type, text as rows, one record or all`, async () => {
    const spec = recordSpec(version);
    const file = write(`records${version}.nc`, spec);
    const nc = await openNetcdf(file);
    try {
      assert.equal(nc.version, version);
      assert.equal(nc.dimensions.get('Time'), 3);
      assert.deepEqual(nc.attributes, { title: 'records ° test', scalars: -2 });
      assert.deepEqual(nc.read('Times'), [
        '2018-07-19_10:00:00',
        '2018-07-19_11:00:00',
        '2018-07-19_12:00:00',
      ]);
      assert.deepEqual(nc.read('Times', { 0: 1 }), ['2018-07-19_11:00:00']);
      assert.deepEqual(nc.variables.get('T').attributes, { _FillValue: -9999 });
      assert.deepEqual(nc.variables.get('flags').attributes, { valid_range: [-100, 100] });
      for (const variable of spec.variables.filter((v) => v.type !== 'char')) {
        const values = nc.read(variable.name);
        assert.equal(values.constructor.name, typedArrayOf(variable.type));
        assert.deepEqual(Array.from(values), variable.data, variable.name);
      }
      assert.deepEqual(
        Array.from(nc.read('T', { 0: 2 })),
        [200.25, 201.25, 202.25, 203.25, 204.25, 205.25],
      );
      assert.deepEqual(Array.from(nc.read('flags', { 0: 1, 1: 2 })), [6]);
      assert.deepEqual(Array.from(nc.read('counts', { 0: 1, 2: 0 })), [-99, -102]);
    } finally {
      nc.close();
    }
  });
}

test('a lone record variable of 2-byte values has unpadded records', async () => {
  const data = [1, 2, 3, 4, 5, 6, 7, 8, 9];
  const file = write('lone.nc', {
    dimensions: { time: 3, x: 3 },
    record: 'time',
    variables: [{ name: 'v', dimensions: ['time', 'x'], type: 'short', data }],
  });
  // 3 records of 6 bytes, then the file's padding to 4 bytes
  const header = fs.statSync(file).size - 20;
  assert.equal(fs.readFileSync(file).readInt16BE(header + 6), 4);
  const nc = await openNetcdf(file);
  assert.deepEqual(Array.from(nc.read('v', { 0: 1 })), [4, 5, 6]);
  assert.deepEqual(Array.from(nc.read('v')), data);
  nc.close();
});

test('CDF-5 types: unsigned, 64-bit integers (as doubles), 64-bit sizes', async () => {
  const file = write('cdf5.nc', {
    version: 5,
    dimensions: { n: 3 },
    attributes: {
      big: { type: 'int64', values: [2 ** 40] },
      u: { type: 'ushort', values: [65535] },
    },
    variables: [
      { name: 'a', dimensions: ['n'], type: 'ubyte', data: [0, 200, 255] },
      { name: 'b', dimensions: ['n'], type: 'uint', data: [1, 2 ** 32 - 1, 7] },
      { name: 'c', dimensions: ['n'], type: 'int64', data: [-(2 ** 40), 0, 2 ** 50] },
      { name: 'd', dimensions: ['n'], type: 'uint64', data: [1, 2, 3] },
    ],
  });
  const nc = await openNetcdf(file);
  assert.deepEqual(nc.attributes, { big: 2 ** 40, u: 65535 });
  assert.deepEqual(
    [...nc.variables.values()].map((v) => v.type),
    ['ubyte', 'uint', 'int64', 'uint64'],
  );
  assert.deepEqual(nc.read('a'), new Uint8Array([0, 200, 255]));
  assert.deepEqual(nc.read('b'), new Uint32Array([1, 2 ** 32 - 1, 7]));
  assert.deepEqual(nc.read('c'), new Float64Array([-(2 ** 40), 0, 2 ** 50]));
  assert.deepEqual(nc.read('d', { 0: 2 }), new Float64Array([3]));
  nc.close();
});

test('a file being written (numrecs STREAMING) has the records it holds', async () => {
  const spec = recordSpec(1);
  const bytes = writeNetcdf3(spec);
  bytes.writeUInt32BE(0xffffffff, 4);
  const file = path.join(folder, 'streaming.nc');
  fs.writeFileSync(file, bytes);
  const nc = await openNetcdf(file);
  assert.equal(nc.dimensions.get('Time'), 3);
  assert.deepEqual(Array.from(nc.read('step')), [0, 60.5, 121]);
  nc.close();
});

/** Opening gives an InputError naming the file and what is wrong, never a RangeError. */
async function assertRefused(file, why) {
  await assert.rejects(openNetcdf(file), (error) => {
    assert.equal(error.name, 'InputError', error.stack);
    assert.ok(error.message.startsWith(`${file}: `), error.message);
    assert.match(error.message, why);
    assert.match(error.message, /copy or write it again/);
    return true;
  });
}

test('truncated files: in the header, in the data, and a record cut short', async () => {
  const whole = writeNetcdf3(recordSpec(2));
  const cut = (name, length) => {
    const file = path.join(folder, name);
    fs.writeFileSync(file, whole.subarray(0, length));
    return file;
  };
  for (const length of [4, 9, 40, 200, 500])
    await assertRefused(cut(`header${length}.nc`, length), /header ends early|truncated/);
  await assertRefused(cut('data.nc', whole.length - 10), /past the end of the file.*truncated/);
});

test(
  'a truncated real file is refused at the variable its data lacks',
  { skip: chem.skip },
  async () => {
    const file = path.join(folder, 'chem_cut.nc');
    const fd = fs.openSync(chem.file, 'r');
    const bytes = Buffer.alloc(Math.floor(fs.fstatSync(fd).size / 2));
    fs.readSync(fd, bytes, 0, bytes.length, 0);
    fs.closeSync(fd);
    fs.writeFileSync(file, bytes);
    await assertRefused(
      file,
      /variable \w+ has its data up to byte \d+ \(11 records\), past the end/,
    );
  },
);

test('corrupt headers: absurd sizes, wrong tags, unknown types, offsets past the end', async () => {
  const spec = {
    dimensions: { y: 4, x: 5 },
    variables: [{ name: 'v', dimensions: ['y', 'x'], type: 'float', data: new Array(20).fill(1) }],
  };
  const good = writeNetcdf3(spec);
  const patched = (name, edit) => {
    const bytes = Buffer.from(good);
    edit(bytes);
    const file = path.join(folder, name);
    fs.writeFileSync(file, bytes);
    return file;
  };
  const at = (text) => good.indexOf(Buffer.from(text));
  // dimension lengths of 2^32 - 1: 4 × 10^19 bytes, which no file has
  await assertRefused(
    patched('huge.nc', (b) => {
      b.writeUInt32BE(0xffffffff, at('y') + 4);
      b.writeUInt32BE(0xffffffff, at('x') + 4);
    }),
    /variable v declares 4294967295 × 4294967295 values/,
  );
  await assertRefused(
    patched('long.nc', (b) => b.writeUInt32BE(0xffff, at('y') + 4)),
    /variable v has its data up to byte \d+, past the end of the file/,
  );
  await assertRefused(
    patched('dimensions.nc', (b) => b.writeUInt32BE(0x7fffffff, 12)),
    /2147483647 dimensions declared/,
  );
  await assertRefused(
    patched('tag.nc', (b) => b.writeUInt32BE(99, 8)),
    /tag 99/,
  );
  const type = at('v') + 4 + 4 + 8 + 8;
  await assertRefused(
    patched('type.nc', (b) => b.writeUInt32BE(9, type)),
    /variable v of type 9/,
  );
  await assertRefused(
    patched('begin.nc', (b) => b.writeUInt32BE(0x7ffffff0, type + 8)),
    /past the end of the file/,
  );
  await assertRefused(
    patched('inside.nc', (b) => b.writeUInt32BE(8, type + 8)),
    /starts at byte 8, inside the header/,
  );
  await assertRefused(
    patched('dimension.nc', (b) => b.writeUInt32BE(7, at('v') + 8)),
    /variable v on dimension 7, of 2/,
  );
});

test('names in a corrupt header are quoted with their control bytes escaped', async () => {
  const bytes = writeNetcdf3({
    dimensions: { x: 2 },
    variables: [{ name: 'a\nb\x07', dimensions: ['x'], type: 'short', data: [1, 2] }],
  });
  const type = bytes.indexOf(Buffer.from('a\nb\x07')) + 4 + 4 + 4 + 8;
  bytes.writeUInt32BE(77, type);
  const file = path.join(folder, 'control.nc');
  fs.writeFileSync(file, bytes);
  await assertRefused(file, /variable a\\x0ab\\x07 of type 77/);
});

test('the converter says what is wrong with a truncated NetCDF-3 file, without a stack', () => {
  const whole = writeNetcdf3(recordSpec(1));
  const file = path.join(folder, 'cut.nc');
  fs.writeFileSync(file, whole.subarray(0, whole.length - 30));
  const { code, stderr } = runTool('tools/convert.js', [
    '--out',
    path.join(folder, 'out'),
    '--var',
    `T=${file}:T`,
  ]);
  assert.equal(code, 1);
  assert.match(
    stderr,
    new RegExp(`^error: ${file}: variable \\w+ has its data .* copy or write`, 'm'),
  );
  assert.doesNotMatch(stderr, /\n\s+at /);
});
