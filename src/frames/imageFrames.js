// Frames that are image files: PNG atlases of the dataset contract (red = code, alpha 0 missing)
// and NRRD volumes (ImageTexture3D, PixelTexture3D), told apart by their bytes, never by their
// names. Fetched once into the browser's cache, decoded exactly (imagePixels.js) and bounded by
// what their headers declare (src/shared/frameBounds.js) before they are decoded.
import { unpackAtlas } from '../shared/atlasLayout.js';
import { checkImageSize, pngSize } from '../shared/frameBounds.js';
import { codesOfNrrd, isNrrd, readNrrd } from '../shared/nrrd.js';
import { readPngText } from '../shared/pngText.js';
import { codeHistogram } from './codeCounts.js';
import { imagePixels } from './imagePixels.js';

/**
 * The frame's bytes as a Blob, or an error saying why (`refused(reason)` words it): a web page a
 * server gave for a missing file is no frame.
 */
async function fetchFrame(
  url,
  refused = (reason) => `the frame ${url} cannot be loaded (${reason})`,
) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(refused(`HTTP ${response.status}`));
  if (/^text\/html\b/i.test(response.headers.get('content-type') ?? ''))
    throw new Error(refused('the server answered with a web page'));
  return response.blob();
}

/** The RGBA pixels of a PNG atlas frame, the size dataset.json promises checked. */
async function atlasPixels(url, size) {
  const image = await imagePixels(await fetchFrame(url), { where: `the frame ${url}` });
  const { width, height } = size ?? image;
  if (image.width !== width || image.height !== height)
    throw new Error(
      `the frame ${url} is ${image.width}×${image.height} pixels, but dataset.json's atlas says ${width}×${height}; convert the dataset again`,
    );
  return image;
}

/** The name an NRRD volume goes by in messages. */
function nrrdName(url, nrrd = null) {
  if (nrrd?.content) return nrrd.content;
  return url.startsWith('blob:') ? 'a PixelTexture3D' : `the NRRD volume ${url}`;
}

/** Whether bytes are a DICOM file (its preamble, then "DICM"). */
function isDicom(bytes) {
  if (bytes.byteLength < 132) return false;
  return String.fromCharCode(...new Uint8Array(bytes, 128, 4)) === 'DICM';
}

/** An image frame for the GPU (see index.js): an atlas's pixels, or an NRRD volume's codes. */
async function decode(url, { largest } = {}) {
  const refused = (reason) => `cannot load the atlas ${url} (${reason})`;
  const bytes = await (await fetchFrame(url, refused)).arrayBuffer();
  if (isNrrd(bytes)) {
    const nrrd = await readNrrd(bytes, nrrdName(url));
    return {
      volume: {
        codes: codesOfNrrd(nrrd),
        sizes: nrrd.sizes,
        spacings: nrrd.spacings,
        name: nrrdName(url, nrrd),
      },
    };
  }
  if (isDicom(bytes))
    throw new Error(
      `${url} is DICOM, which Canyon does not read: convert the series to NRRD (e.g. with 3D Slicer or plastimatch)`,
    );
  const text = readPngText(bytes);
  const size = pngSize(bytes);
  if (size) checkImageSize(`the atlas ${url}`, size, largest);
  let image;
  try {
    image = await imagePixels(new Blob([bytes]));
  } catch {
    throw new Error(`the atlas ${url} is not an image the browser can decode`);
  }
  const layout = text['canyon:atlas'] ? JSON.parse(text['canyon:atlas']) : null;
  return { atlas: { width: image.width, height: image.height, data: image.data, layout } };
}

export const imageFrames = {
  kind: 'image',
  accepts: () => true,
  arrive: (url) => fetchFrame(url).then(() => true),
  codes: async (url, atlas) => unpackAtlas((await atlasPixels(url, null)).data, atlas, 4, 1),
  histogram: async (url, atlas) => codeHistogram((await atlasPixels(url, atlas)).data),
  decode,
};
