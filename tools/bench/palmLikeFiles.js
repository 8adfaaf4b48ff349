// Large PALM-like files for the convert-netcdf benchmark, written one level at a time so that the
// writer stays small however large the file: theta on the mass grid (x, y, zu_3d) and u, v, w on
// PALM's staggered faces (xu, yv, zw_3d), float32, with the fill value inside a few building
// blocks and PALM's ghost level zu_3d = 0. As NetCDF-3 (CDF-2, 64-bit offsets) with records
// along time, or as NetCDF-4 (HDF5 with dimension scales, written with h5wasm), chunked by frame.
import fs from 'node:fs';
import { netcdf3Layout } from '../fixtures/netcdf3Writer.js';

export const FILL = -999999;
const SPACING = 2;
/** Blocks of cells [i0, i1) × [j0, j1) standing `height` metres. */
const BUILDINGS = [
  { i: [100, 160], j: [100, 160], height: 10 },
  { i: [250, 330], j: [120, 180], height: 20 },
  { i: [120, 180], j: [300, 400], height: 30 },
  { i: [350, 450], j: [350, 420], height: 40 },
];

/** The axes of a grid of nx × ny × nz cells and `frames` time steps (PALM's values). */
export function palmAxes({ nx, ny, nz, frames }) {
  const range = (count, at) => Float64Array.from({ length: count }, (_, n) => at(n));
  return {
    time: range(frames, (t) => 60 * t),
    zu_3d: range(nz, (k) => (k === 0 ? 0 : (k - 0.5) * SPACING)),
    zw_3d: range(nz, (k) => k * SPACING),
    y: range(ny, (j) => (j + 0.5) * SPACING),
    yv: range(ny, (j) => j * SPACING),
    x: range(nx, (i) => (i + 0.5) * SPACING),
    xu: range(nx, (i) => i * SPACING),
  };
}

export const PALM_VARIABLES = [
  { name: 'theta', axes: ['zu_3d', 'y', 'x'], units: 'K' },
  { name: 'u', axes: ['zu_3d', 'y', 'xu'], units: 'm/s' },
  { name: 'v', axes: ['zu_3d', 'yv', 'x'], units: 'm/s' },
  { name: 'w', axes: ['zw_3d', 'y', 'x'], units: 'm/s' },
];

/**
 * Fills `out` (ny × nx) with level k of a variable at time step t: smooth fields, the fill value
 * where the point (a centre or a face) lies in a building or on its walls, and below the ground.
 */
function fillLevel(variable, axes, t, k, out) {
  const [zName, yName, xName] = variable.axes;
  const z = axes[zName][k];
  const ys = axes[yName];
  const xs = axes[xName];
  const nx = xs.length;
  const phase = 0.3 * t;
  for (let j = 0; j < ys.length; j++) {
    const wave = Math.cos(ys[j] / 40 + phase);
    const row = j * nx;
    for (let i = 0; i < nx; i++) {
      const sway = Math.sin(xs[i] / 50);
      out[row + i] =
        variable.name === 'theta'
          ? 295 + 0.01 * z + 0.8 * sway * wave + 0.05 * t
          : variable.name === 'u'
            ? 2 + 0.02 * z + sway * wave
            : variable.name === 'v'
              ? -1 + 0.5 * wave
              : 0.1 * sway * wave;
    }
    for (const building of BUILDINGS) {
      const inside = (value, [low, high]) => value >= low * SPACING && value <= high * SPACING;
      if (z > building.height || !inside(ys[j], building.j)) continue;
      for (let i = 0; i < nx; i++) if (inside(xs[i], building.i)) out[row + i] = FILL;
    }
    if (z === 0 && zName === 'zu_3d') out.fill(FILL, row, row + nx);
  }
}

const coordinateAttributes = (name) => ({
  units: name === 'time' ? 'seconds since 2019-03-06 10:00:00 +00' : 'meters',
  axis: name === 'time' ? 'T' : name[0].toUpperCase(),
});

/** A NetCDF-3 (CDF-2) file, written a level at a time at its offsets. */
export function writePalmNetcdf3(file, grid) {
  const axes = palmAxes(grid);
  const dimensions = Object.fromEntries(Object.entries(axes).map(([n, v]) => [n, v.length]));
  const spec = {
    version: 2,
    dimensions,
    record: 'time',
    attributes: { title: 'PALM-like benchmark', origin_time: '2019-03-06 10:00:00 +00' },
    variables: [
      ...Object.keys(axes).map((name) => ({
        name,
        dimensions: [name],
        type: 'double',
        attributes: coordinateAttributes(name),
      })),
      ...PALM_VARIABLES.map((variable) => ({
        name: variable.name,
        dimensions: ['time', ...variable.axes],
        type: 'float',
        attributes: {
          units: variable.units,
          long_name: variable.name,
          _FillValue: { type: 'float', values: [FILL] },
        },
      })),
    ],
  };
  const layout = netcdf3Layout(spec);
  const placed = Object.fromEntries(layout.variables.map((variable) => [variable.name, variable]));
  const fd = fs.openSync(file, 'w');
  try {
    fs.writeSync(fd, layout.header, 0, layout.header.length, 0);
    const bigEndian = (values) => Buffer.from(values.buffer, values.byteOffset, values.byteLength);
    for (const [name, values] of Object.entries(axes)) {
      const bytes = bigEndian(values.slice()).swap64();
      const { begin, record } = placed[name];
      for (let n = 0; n < values.length; n++) {
        const at = record ? begin + n * layout.recordSize : begin + 8 * n;
        fs.writeSync(fd, bytes, 8 * n, 8, at);
      }
    }
    const level = new Float32Array(grid.nx * grid.ny);
    for (let t = 0; t < grid.frames; t++) {
      for (const variable of PALM_VARIABLES) {
        const begin = placed[variable.name].begin + t * layout.recordSize;
        for (let k = 0; k < grid.nz; k++) {
          fillLevel(variable, axes, t, k, level);
          const bytes = bigEndian(level).swap32();
          fs.writeSync(fd, bytes, 0, bytes.length, begin + k * bytes.length);
        }
      }
    }
  } finally {
    fs.closeSync(fd);
  }
}

/** A NetCDF-4 file: coordinate variables as dimension scales, each variable chunked by frame. */
export async function writePalmNetcdf4(file, grid) {
  const { default: h5wasm } = await import('h5wasm/node');
  await h5wasm.ready;
  const axes = palmAxes(grid);
  const h5 = new h5wasm.File(file, 'w');
  try {
    h5.create_attribute('title', 'PALM-like benchmark');
    h5.create_attribute('origin_time', '2019-03-06 10:00:00 +00');
    for (const [name, values] of Object.entries(axes)) {
      const scale = h5.create_dataset({ name, data: values });
      for (const [key, value] of Object.entries(coordinateAttributes(name)))
        scale.create_attribute(key, value);
      scale.make_scale(name);
    }
    const level = new Float32Array(grid.nx * grid.ny);
    for (const variable of PALM_VARIABLES) {
      const shape = [grid.frames, grid.nz, grid.ny, grid.nx];
      const dataset = h5.create_dataset({
        name: variable.name,
        data: new Float32Array(0),
        shape: [0, ...shape.slice(1)],
        maxshape: [null, ...shape.slice(1)],
        chunks: [1, ...shape.slice(1)],
      });
      dataset.resize(shape);
      dataset.create_attribute('units', variable.units);
      dataset.create_attribute('long_name', variable.name);
      dataset.create_attribute('_FillValue', new Float32Array([FILL]));
      ['time', ...variable.axes].forEach((axis, index) => dataset.attach_scale(index, axis));
      for (let t = 0; t < grid.frames; t++) {
        for (let k = 0; k < grid.nz; k++) {
          fillLevel(variable, axes, t, k, level);
          dataset.write_slice([[t, t + 1], [k, k + 1], [], []], level);
        }
      }
    }
  } finally {
    h5.close();
  }
}
