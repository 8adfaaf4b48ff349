// The exact RGBA bytes of an image file in the browser: no premultiplied alpha and no colour
// management, which would change the codes of an atlas or the entries of a transfer function.
import { checkImageSize, pngSize } from '../shared/frameBounds.js';

/**
 * { width, height, data (RGBA bytes) } of a PNG (a Blob); rejects when it is not an image, and,
 * before decoding it, when its header declares more than `largest` pixels a side (frameBounds.js:
 * a few bytes can declare 10⁵ × 10⁵ pixels). `where` names it in that error.
 */
export async function imagePixels(blob, { where = 'the image', largest } = {}) {
  const size = pngSize(new Uint8Array(await blob.slice(0, 24).arrayBuffer()));
  if (size) checkImageSize(where, size, largest);
  const bitmap = await createImageBitmap(blob, {
    premultiplyAlpha: 'none',
    colorSpaceConversion: 'none',
  });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const context = canvas.getContext('2d', { willReadFrequently: true });
  context.drawImage(bitmap, 0, 0);
  bitmap.close();
  const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
  return { width: canvas.width, height: canvas.height, data };
}
