// Frame sources, the page half: where a frame's codes come from, told by its URL, listed here
// once. A frame is named by one URL wherever it goes (dataset.json's frames, VolumeData's
// setFrames, the viewer's tools); each source answers for the URLs it accepts:
//   kind                      'image' (a PNG atlas or an NRRD volume, told by its bytes), 'store'
//                             (a frame of a Zarr store, STORE.zarr#VARIABLE/T), or a test's own
//   accepts(url)              whether the frame at `url` is this source's
//   arrive(url)               resolves once the frame is at hand for drawing (an image fetched
//                             into the browser's cache; a store's frame at once: its bricks stream)
//   codes(url, atlas)         the frame's codes at the grid's resolution, one byte a voxel,
//                             i + nx (j + ny k) (atlas: the dataset's layout, for image frames)
//   histogram(url, atlas)     counts of the codes 1..255 (codeCounts.js), missing left out
//   overview(url)             optional: { codes, dimensions } of the frame at a coarse level, for
//                             what needs its whole shape but not every voxel (the first transfer
//                             function), where reading it whole would cost (a store's)
//   region(url, dimensions, region)
//                             optional: { code(i, j, k) } reading only what a tool's region
//                             crosses (frameVolume.js), for frames too large to read whole
//   decode(url, { largest })  for the GPU half: { atlas: { width, height, data (RGBA), layout } }
//                             or { volume: { codes, sizes, spacings, name } }, bounded by the
//                             GPU's largest texture; a store's frames the GPU half reads itself,
//                             level by level or brick by brick (src/render/zarrTextures.js)
// The GPU half (src/render/volumeTextures.js) uploads what `decode` gives, whatever the source.
// Adding a frame source is a module and a line below (a test may add its own at runtime, as
// FRAME_SOURCES is the list every caller reads).
import { imageFrames } from './imageFrames.js';
import { storeFrames } from './storeFrames.js';

// the first that accepts a URL reads it: the image source accepts every URL, so it is last
export const FRAME_SOURCES = [storeFrames, imageFrames];

/** The frame source that reads the frame at `url`. */
export function frameSource(url) {
  return FRAME_SOURCES.find((source) => source.accepts(url));
}
