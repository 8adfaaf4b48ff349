// Encodes a frame's atlas PNG from its spilled float32 files a band of image rows at a time: a
// band is rows j0 … j1 - 1 of one row of tiles, that is of slicesOverX slices, read from the raw
// files by byte offset, coded (valueEncoding.js) and laid out as packAtlas lays them, and written
// as it comes (pngStream.js). A worker holds a band of each component, never a frame.
import fs from 'node:fs';
import { encodeScalarField, encodeVectorField } from '../../src/shared/valueEncoding.js';
import { writePngStream } from '../io/pngStream.js';
import { collectGarbage } from '../support/collectGarbage.js';

/** About how many voxels of each component a band holds. */
export const BAND_VOXELS = 2 ** 19;
/** Bands between two collections of the garbage they leave. */
const GARBAGE_BANDS = 8;

/**
 * The bands of an atlas, top to bottom: { tileRow, slices (the first and past the last slice of
 * the tile row), j0, j1 } with tile rows cut into runs of image rows of about `bandVoxels` voxels.
 */
export function atlasBands(layout, bandVoxels = BAND_VOXELS) {
  const { slicesOverX, slicesOverY, tileWidth, tileHeight, numberOfSlices } = layout;
  const rows = Math.max(
    1,
    Math.min(tileHeight, Math.floor(bandVoxels / (slicesOverX * tileWidth))),
  );
  const bands = [];
  for (let tileRow = 0; tileRow < slicesOverY; tileRow++) {
    const first = tileRow * slicesOverX;
    const slices = [Math.min(first, numberOfSlices), Math.min(first + slicesOverX, numberOfSlices)];
    for (let j0 = 0; j0 < tileHeight; j0 += rows)
      bands.push({ tileRow, slices, j0, j1: Math.min(tileHeight, j0 + rows) });
  }
  return bands;
}

/**
 * Writes the atlas PNG of one frame from its raw files (one per component: a scalar's, or the
 * wind's two or three, float32 in voxel order) and returns the counts of the encoding and the
 * PNG's size: { below, above, missing, bytes }.
 */
export async function encodeAtlasPng(
  { rawFiles, kind, range, layout, pngFile, text },
  bandVoxels = BAND_VOXELS,
) {
  const channels = kind === 'vector' ? 3 : 1;
  const { tileWidth: nx, tileHeight: ny, width, height } = layout;
  const counts = { below: 0, above: 0, missing: 0 };
  const fds = rawFiles.map((file) => fs.openSync(file, 'r'));
  try {
    const rawFloats = nx * ny * layout.numberOfSlices;
    for (const [n, fd] of fds.entries()) {
      const size = fs.fstatSync(fd).size;
      if (size !== rawFloats * 4)
        throw new Error(`${rawFiles[n]}: ${size} bytes, not the ${rawFloats * 4} of its grid`);
    }
    const bands = atlasBands(layout, bandVoxels);
    const largest = Math.max(...bands.map(({ j0, j1 }) => (j1 - j0) * nx * layout.slicesOverX));
    const fields = fds.map(() => new Float32Array(largest));
    const codes = new Uint8Array(largest * channels);
    const pixels = new Uint8Array((largest / nx) * width * channels);
    function* rows() {
      for (const [n, { slices, j0, j1 }] of bands.entries()) {
        // the compressed chunks written so far are garbage V8 frees lazily: collect now and then
        if (n % GARBAGE_BANDS === GARBAGE_BANDS - 1) collectGarbage();
        const bandRows = j1 - j0;
        const slab = bandRows * nx;
        const voxels = (slices[1] - slices[0]) * slab;
        // the slices' rows j0 … j1 - 1, one slice after the other
        fds.forEach((fd, c) => {
          const bytes = new Uint8Array(fields[c].buffer);
          for (let k = slices[0]; k < slices[1]; k++)
            readFully(fd, bytes, (k - slices[0]) * slab * 4, slab * 4, (k * ny + j0) * nx * 4);
        });
        const views = fields.map((field) => field.subarray(0, voxels));
        const encoded =
          channels === 3
            ? encodeVectorField(views, range, codes)
            : encodeScalarField(views[0], range, codes);
        counts.below += encoded.below;
        counts.above += encoded.above;
        counts.missing += encoded.missing;
        // laid out as packAtlas lays them; tiles past the last slice stay 0 (missing)
        const image = pixels.subarray(0, bandRows * width * channels);
        image.fill(0);
        const rowBytes = nx * channels;
        for (let s = 0; s < slices[1] - slices[0]; s++) {
          for (let j = 0; j < bandRows; j++) {
            const source = (s * slab + j * nx) * channels;
            image.set(codes.subarray(source, source + rowBytes), (j * width + s * nx) * channels);
          }
        }
        yield image;
      }
    }
    const bytes = await writePngStream(pngFile, { width, height, channels, text }, rows());
    return { ...counts, bytes };
  } finally {
    for (const fd of fds) fs.closeSync(fd);
  }
}

/** Reads `length` bytes of a raw file at `position` into `buffer` at `offset`, or throws. */
export function readFully(fd, buffer, offset, length, position) {
  for (let done = 0; done < length;) {
    const got = fs.readSync(fd, buffer, offset + done, length - done, position + done);
    if (got === 0) throw new Error('a raw frame file ends early');
    done += got;
  }
}
