// The atlas layout of the dataset contract (X3DOM's ImageTextureAtlas convention): slice k is the
// tile in column k % slicesOverX and row floor(k / slicesOverX), rows counted from the top of the
// image; inside a tile, pixel (i, j) holds voxel (i, j, k). Shared by the converter and the nodes.

/** Largest atlas side we write: the WebGL MAX_TEXTURE_SIZE of common GPUs. */
export const MAX_ATLAS_SIDE = 16384;

/**
 * Chooses the tile grid for a volume of `dimensions` [nx, ny, nz]: the most square image (the
 * smallest longer side, then the smallest area) that holds all slices.
 */
export function atlasLayout(dimensions) {
  const [nx, ny, nz] = dimensions;
  let best = null;
  for (let slicesOverX = 1; slicesOverX <= nz; slicesOverX++) {
    const slicesOverY = Math.ceil(nz / slicesOverX);
    const width = slicesOverX * nx;
    const height = slicesOverY * ny;
    const side = Math.max(width, height);
    const area = width * height;
    if (!best || side < best.side || (side === best.side && area < best.area)) {
      best = { slicesOverX, slicesOverY, width, height, side, area };
    }
  }
  if (best.side > MAX_ATLAS_SIDE) {
    throw new RangeError(
      `a ${nx}×${ny}×${nz} grid needs an atlas of ${best.width}×${best.height} pixels, more than ` +
        `the ${MAX_ATLAS_SIDE} pixels a GPU texture can have; crop or subsample the grid`,
    );
  }
  return {
    numberOfSlices: nz,
    slicesOverX: best.slicesOverX,
    slicesOverY: best.slicesOverY,
    tileWidth: nx,
    tileHeight: ny,
    width: best.width,
    height: best.height,
  };
}

/** Pixel (column, row) of voxel (i, j, k) in the atlas image. */
export function atlasPixel(layout, i, j, k) {
  const tileColumn = k % layout.slicesOverX;
  const tileRow = Math.floor(k / layout.slicesOverX);
  return [tileColumn * layout.tileWidth + i, tileRow * layout.tileHeight + j];
}

/**
 * Packs voxel codes (index i + nx * (j + ny * k), `channels` interleaved bytes per voxel) into an
 * atlas image with the same number of channels per pixel. Unused tiles stay 0 (missing): an
 * `image` passed in to be reused must come zeroed there.
 */
export function packAtlas(codes, layout, channels = 1, image = null) {
  const { tileWidth: nx, tileHeight: ny, numberOfSlices: nz, width } = layout;
  image ??= new Uint8Array(layout.width * layout.height * channels);
  const rowBytes = nx * channels;
  for (let k = 0; k < nz; k++) {
    const [column0, row0] = atlasPixel(layout, 0, 0, k);
    for (let j = 0; j < ny; j++) {
      const source = nx * (j + ny * k) * channels;
      const target = ((row0 + j) * width + column0) * channels;
      image.set(codes.subarray(source, source + rowBytes), target);
    }
  }
  return image;
}

/**
 * The inverse of packAtlas: reads voxel codes out of an atlas image with `imageChannels` bytes
 * per pixel, keeping the first `channels` of each.
 */
export function unpackAtlas(image, layout, imageChannels = 1, channels = 1) {
  const { tileWidth: nx, tileHeight: ny, numberOfSlices: nz, width } = layout;
  const codes = new Uint8Array(nx * ny * nz * channels);
  for (let k = 0; k < nz; k++) {
    const [column0, row0] = atlasPixel(layout, 0, 0, k);
    for (let j = 0; j < ny; j++) {
      let source = ((row0 + j) * width + column0) * imageChannels;
      let target = nx * (j + ny * k) * channels;
      for (let i = 0; i < nx; i++, source += imageChannels) {
        for (let c = 0; c < channels; c++) codes[target++] = image[source + c];
      }
    }
  }
  return codes;
}
