// Writes a grid as an EULAG-style text dump ("x y z value" per line, cell centres in metres),
// formatting numbers as bytes into a fixed buffer, so that multi-gigabyte sample and benchmark
// inputs are quick to make. Formats: "fixed" (x, y, z with one decimal, the value with
// `decimals`) and "E15.7" (Fortran list output, four E15.7 columns). Missing values (NaN) are
// written as -1e34.
import fs from 'node:fs';

const BUFFER_BYTES = 1 << 20;
const MAX_LINE_BYTES = 128;

/**
 * @param {string} file
 * @param {Float32Array|Float64Array} values voxel order i + nx * (j + ny * k), NaN = missing
 * @param {{ dimensions: number[], spacing: number[] }} grid coordinates are (i + 1/2) * spacing
 * @param {{ format?: 'fixed' | 'E15.7', decimals?: number, order?: 'x-fastest' | 'z-fastest' }} options
 */
export function writeEulagDump(file, values, grid, options = {}) {
  const format = options.format ?? 'fixed';
  const decimals = options.decimals ?? 4;
  const [nx, ny, nz] = grid.dimensions;
  const [dx, dy, dz] = grid.spacing;
  const buffer = Buffer.allocUnsafe(BUFFER_BYTES);
  const partial = `${file}.partial`;
  const fd = fs.openSync(partial, 'w');
  let p = 0;
  const flush = () => {
    fs.writeSync(fd, buffer, 0, p);
    p = 0;
  };
  const writePoint = (i, j, k) => {
    const value = values[i + nx * (j + ny * k)];
    const v = value !== value ? -1e34 : value;
    if (format === 'E15.7') {
      p = writeE15(buffer, p, (i + 0.5) * dx);
      p = writeE15(buffer, p, (j + 0.5) * dy);
      p = writeE15(buffer, p, (k + 0.5) * dz);
      p = writeE15(buffer, p, v);
    } else {
      p = writeFixed(buffer, p, (i + 0.5) * dx, 1);
      buffer[p++] = 32;
      p = writeFixed(buffer, p, (j + 0.5) * dy, 1);
      buffer[p++] = 32;
      p = writeFixed(buffer, p, (k + 0.5) * dz, 1);
      buffer[p++] = 32;
      if (value !== value) p += buffer.write('-1.0E+34', p, 'latin1');
      else p = writeFixed(buffer, p, v, decimals);
    }
    buffer[p++] = 10;
    if (p > BUFFER_BYTES - MAX_LINE_BYTES) flush();
  };
  try {
    if (options.order === 'z-fastest') {
      for (let i = 0; i < nx; i++)
        for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) writePoint(i, j, k);
    } else {
      for (let k = 0; k < nz; k++)
        for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) writePoint(i, j, k);
    }
    flush();
  } finally {
    fs.closeSync(fd);
  }
  fs.renameSync(partial, file);
}

const POWERS = [1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9];
const DIGITS = new Uint8Array(24);

/** Writes the non-negative integer n (< 2^53) as decimal digits, at least `minDigits` of them. */
function writeInteger(buffer, p, n, minDigits) {
  let count = 0;
  do {
    DIGITS[count++] = 48 + (n % 10);
    n = Math.floor(n / 10);
  } while (n > 0);
  while (count < minDigits) DIGITS[count++] = 48;
  while (count > 0) buffer[p++] = DIGITS[--count];
  return p;
}

/** value with a fixed number of decimals, e.g. 301.2345 */
export function writeFixed(buffer, p, value, decimals) {
  const scaled = Math.round(Math.abs(value) * POWERS[decimals]);
  if (value < 0 && scaled !== 0) buffer[p++] = 45;
  const whole = Math.floor(scaled / POWERS[decimals]);
  p = writeInteger(buffer, p, whole, 1);
  if (decimals > 0) {
    buffer[p++] = 46;
    p = writeInteger(buffer, p, scaled - whole * POWERS[decimals], decimals);
  }
  return p;
}

/** Fortran E15.7: right-aligned in 15 columns, e.g. "  0.3012345E+03" */
export function writeE15(buffer, p, value) {
  let exponent = 0;
  let mantissa = 0;
  const magnitude = Math.abs(value);
  if (magnitude > 0) {
    exponent = Math.floor(Math.log10(magnitude)) + 1;
    mantissa = Math.round((magnitude / 10 ** exponent) * 1e7);
    if (mantissa >= 1e7) {
      mantissa = Math.round(mantissa / 10);
      exponent++;
    } else if (mantissa < 1e6) {
      mantissa *= 10;
      exponent--;
    }
  }
  buffer[p++] = 32;
  buffer[p++] = value < 0 && mantissa > 0 ? 45 : 32;
  buffer[p++] = 48;
  buffer[p++] = 46;
  p = writeInteger(buffer, p, mantissa, 7);
  buffer[p++] = 69;
  buffer[p++] = exponent < 0 ? 45 : 43;
  return writeInteger(buffer, p, Math.abs(exponent), 2);
}
