// A run's bricks as the chunks of a Zarr array: each brick's codes cut out of the run (channel,
// z, y, x order, the chunk's C order), its smallest and largest valid code (for empty-space
// skipping), and its gzip stream. A brick with no valid code is not written: Zarr reads a
// missing chunk as its fill value, 0, which is missing.
import zlib from 'node:zlib';

/**
 * The brick `b` of a run ({ codes, width }, `brick`³ voxels × channels): its codes and, per
 * channel, [min, max] of the valid codes ([0, 0] when there is none); codes is null when the
 * brick holds only missing voxels. `codes` (channels × brick³) receives them, and is reused.
 */
export function cutBrick(run, b, brick, channels, codes = new Uint8Array(channels * brick ** 3)) {
  const volume = brick * brick * brick;
  const runVolume = brick * brick * run.width;
  const ranges = [];
  let any = false;
  for (let c = 0; c < channels; c++) {
    let min = 256;
    let max = 0;
    for (let z = 0; z < brick; z++)
      for (let y = 0; y < brick; y++) {
        const from = c * runVolume + (z * brick + y) * run.width + b * brick;
        const to = c * volume + (z * brick + y) * brick;
        for (let x = 0; x < brick; x++) {
          const code = run.codes[from + x];
          codes[to + x] = code;
          if (code === 0) continue;
          if (code < min) min = code;
          if (code > max) max = code;
        }
      }
    if (max > 0) any = true;
    ranges.push(max > 0 ? [min, max] : [0, 0]);
  }
  return { codes: any ? codes : null, ranges };
}

/** A chunk's bytes as the array's codecs write them: bytes, then gzip at `level`. */
export function encodeChunk(codes, level) {
  return zlib.gzipSync(codes, { level });
}

/** The codes of a chunk file (the tests read the store back with it). */
export function decodeChunk(bytes) {
  return new Uint8Array(zlib.gunzipSync(bytes));
}
