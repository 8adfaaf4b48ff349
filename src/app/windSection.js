// The wind on the horizontal section: the east and north components of the dataset's vector
// variable at the section's height, in m/s, from the two layers around it as the section's own
// values are (sectionSample.js: linear between the layers' centres, a building's cells missing).
// Read from the wind's frame as an atlas image (its R and G codes decoded over its range); a
// frame only in a store (no PNG atlas) gives no wind here. The last frames decoded are kept, so a
// drag of the section over one frame decodes its image once.
import { frameSource } from '../frames/index.js';
import { atlasPixel } from '../shared/atlasLayout.js';
import { decodeValue } from '../shared/valueEncoding.js';
import { sampleValue } from '../shared/sectionSample.js';

const KEPT = 2;
const kept = new Map();

/**
 * @param {string} url the wind's frame
 * @param {object} dataset dataset.json (its grid and atlas)
 * @param {object} wind the vector variable (its range)
 * @param {object} sample the horizontal section's sample (axisSample's: layers and rule)
 * @returns {Promise<{ u: Float32Array, v: Float32Array } | null>} i + nx j, NaN missing; null
 *   when the frame is no atlas image
 */
export async function windSection(url, dataset, wind, sample) {
  const pixels = await atlasOf(url);
  if (!pixels) return null;
  const [nx, ny] = dataset.grid.dimensions;
  const u = new Float32Array(nx * ny);
  const v = new Float32Array(nx * ny);
  const component = (i, j, k, channel) => {
    const [column, row] = atlasPixel(dataset.atlas, i, j, k);
    const p = 4 * (row * pixels.width + column);
    const { data } = pixels;
    // all three codes 0: missing (the contract's rgb8)
    if (data[p] === 0 && data[p + 1] === 0 && data[p + 2] === 0) return NaN;
    return decodeValue(data[p + channel], wind.range);
  };
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) {
      const n = i + nx * j;
      u[n] = sampleValue(
        component(i, j, sample.lower, 0),
        component(i, j, sample.upper, 0),
        sample,
      );
      v[n] = sampleValue(
        component(i, j, sample.lower, 1),
        component(i, j, sample.upper, 1),
        sample,
      );
    }
  return { u, v };
}

/** The RGBA pixels of an atlas frame ({ width, height, data }), or null for another kind. */
function atlasOf(url) {
  if (!kept.has(url)) {
    const source = frameSource(url);
    const pixels =
      source.kind === 'image'
        ? source.decode(url).then((decoded) => decoded.atlas ?? null)
        : Promise.resolve(null);
    pixels.catch(() => kept.delete(url));
    kept.set(url, pixels);
    while (kept.size > KEPT) kept.delete(kept.keys().next().value);
  }
  return kept.get(url);
}
