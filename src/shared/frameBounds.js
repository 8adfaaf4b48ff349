// The bounds every frame source answers to before it allocates: a PNG atlas by the size its
// header declares, an NRRD volume by its sizes and type, a Zarr chunk by its chunk shape, and
// anything compressed by the size it declares it decompresses to. A file that claims more is
// refused with its name and the bound, so that a few bytes of hostile or damaged data cannot take
// a tab to gigabytes (a gzip bomb, a chunk_shape of 10⁹, a PNG of 10⁵ × 10⁵ pixels).

// the most voxels a page reads as one volume (a gigabyte of codes)
export const MAX_VOLUME_VOXELS = 2 ** 30;
// the most bytes one Zarr chunk may hold decoded (a 64³ brick of float64 is 2 MiB; xarray's
// chunks are a few MiB)
export const MAX_CHUNK_BYTES = 2 ** 28;
// the most voxels and data bytes of an NRRD volume (512 × 512 × 256; its values are read as
// float64, half a gigabyte)
export const MAX_NRRD_VOXELS = 2 ** 26;
export const MAX_NRRD_BYTES = 2 ** 29;
// the longest side of an image a page decodes (the contract's largest atlas side)
export const MAX_IMAGE_SIDE = 16384;

const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/** Whether bytes (an ArrayBuffer or a view) begin with the PNG signature. */
export function isPng(bytes) {
  const start = new Uint8Array(bytes.buffer ?? bytes, bytes.byteOffset ?? 0, 8);
  return start.length === 8 && PNG_SIGNATURE.every((byte, n) => start[n] === byte);
}

/** The { width, height } a PNG's header (IHDR) declares, or null where the bytes are no PNG. */
export function pngSize(bytes) {
  const view = new DataView(bytes.buffer ?? bytes, bytes.byteOffset ?? 0);
  if (view.byteLength < 24 || !isPng(bytes)) return null;
  return { width: view.getUint32(16), height: view.getUint32(20) };
}

/**
 * Refuses an image of `width` × `height` pixels with a side over `largest` (MAX_IMAGE_SIDE, or a
 * GPU's largest texture), naming `where`.
 */
export function checkImageSize(where, { width, height }, largest = MAX_IMAGE_SIDE) {
  const side = Math.min(largest, MAX_IMAGE_SIDE);
  if (width > side || height > side || width < 1 || height < 1)
    throw new Error(
      `${where} is ${width}×${height} pixels, more than the ${side} pixels a side this page reads ` +
        `(its largest texture); convert a smaller or subsampled grid`,
    );
}

/** Refuses `count` items of `bytesEach` over `maxBytes`, before anything is allocated. */
export function checkDecodedSize(where, count, bytesEach, maxBytes, what = 'values') {
  if (!(count * bytesEach <= maxBytes))
    throw new Error(
      `${where} would decode to ${formatBytes(count * bytesEach)} of ${what}, more than the ` +
        `${formatBytes(maxBytes)} Canyon reads of one; it is damaged, or too large to read in a page`,
    );
}

export function formatBytes(bytes) {
  if (!Number.isFinite(bytes)) return 'an unbounded size';
  if (bytes >= 2 ** 30) return `${+(bytes / 2 ** 30).toPrecision(3)} GiB`;
  if (bytes >= 2 ** 20) return `${+(bytes / 2 ** 20).toPrecision(3)} MiB`;
  return `${bytes} bytes`;
}
