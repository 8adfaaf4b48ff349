// Reads one time step stored as a stack of Z-slice PNGs (one image per level, the first at the
// ground), as the seed paper's Madrid data: grey g in 0..255 stands for low + g * (high - low) / 255
// and alpha 0 marks a missing voxel. Image row r is voxel row j = r.
import { readPng } from '../../io/pngFile.js';
import { InputError } from '../../support/InputError.js';

/**
 * @param {string[]} files the slices, bottom first
 * @param {[number, number]} greyRange the values grey 0 and grey 255 stand for
 */
export function readSliceStack(files, greyRange) {
  const [low, high] = greyRange;
  const step = (high - low) / 255;
  let width = 0;
  let height = 0;
  let values = null;
  let bytes = 0;
  let min = Infinity;
  let max = -Infinity;
  let missing = 0;
  files.forEach((file, k) => {
    const slice = readPng(file);
    bytes += slice.bytes;
    if (k === 0) {
      ({ width, height } = slice);
      values = new Float32Array(width * height * files.length);
    } else if (slice.width !== width || slice.height !== height) {
      throw new InputError(
        `${file}: slice is ${slice.width}×${slice.height} but the first slice (${files[0]}) is ` +
          `${width}×${height}; all slices of a stack must have one size`,
      );
    }
    const { rgba } = slice;
    const base = width * height * k;
    for (let n = 0, p = 0; n < width * height; n++, p += 4) {
      if (rgba[p + 3] === 0) {
        values[base + n] = NaN;
        missing++;
        continue;
      }
      const value = Math.fround(low + rgba[p] * step);
      values[base + n] = value;
      if (value < min) min = value;
      if (value > max) max = value;
    }
  });
  return {
    values,
    grid: {
      dimensions: [width, height, files.length],
      spacing: null,
      origin: null,
      coordinates: 'indices',
    },
    points: values.length,
    bytes,
    min,
    max,
    missing,
  };
}
