// The frames of a variable in the page: all fetched in the background (two at a time) so that
// playback never waits, with progress, and decoded on demand for the histogram. The renderer
// reads the same URLs, which the browser then has in its cache; this keeps only whether each
// arrived (and the small histograms), not the images, so memory does not grow with the frames.
import { codeHistogram, codeCounts } from './histogram.js';
import { imagePixels } from '../render/imagePixels.js';
import { isZarrFrame, zarrFrameVolume } from '../shared/zarr/zarrFrames.js';

// a store frame's histogram is counted on a coarse level: the shape of the distribution, quickly
const HISTOGRAM_LEVEL = 2;

export class Frames {
  /**
   * @param {string[]} urls absolute frame URLs; onProgress(loaded, total, failedUrl | null)
   * @param {{ width: number, height: number } | null} size the atlas size dataset.json promises
   */
  constructor(urls, onProgress, size = null) {
    this.urls = urls;
    this.size = size;
    this.onProgress = onProgress;
    this.arrivals = new Map();
    this.histograms = new Map();
    this.loaded = 0;
    this.failed = [];
  }

  /** Fetches every frame; resolves when all have arrived or failed. */
  async prefetch(concurrency = 2) {
    let next = 0;
    const worker = async () => {
      while (next < this.urls.length) {
        const url = this.urls[next++];
        await this.arrival(url).catch(() => {});
      }
    };
    await Promise.all(Array.from({ length: concurrency }, worker));
  }

  /**
   * Resolves when a frame has come (into the browser's cache); rejects when it cannot. A store's
   * frames are not fetched ahead: the renderer reads their bricks level by level.
   */
  arrival(url) {
    if (!this.arrivals.has(url)) {
      const loading = isZarrFrame(url)
        ? Promise.resolve(true)
        : this.fetchBlob(url).then(() => true);
      this.arrivals.set(url, loading);
      loading.then(
        () => {
          this.loaded++;
          this.onProgress(this.loaded, this.urls.length, null);
        },
        (error) => {
          this.failed.push(url);
          this.onProgress(this.loaded, this.urls.length, error.message);
        },
      );
    }
    return this.arrivals.get(url);
  }

  async fetchBlob(url) {
    const response = await fetch(url);
    if (!response.ok)
      throw new Error(`the frame ${url} cannot be loaded (HTTP ${response.status})`);
    // a server's page for missing files (an HTML fallback) must not count as a frame
    if (/^text\/html\b/i.test(response.headers.get('content-type') ?? ''))
      throw new Error(`the frame ${url} cannot be loaded (the server answered with a web page)`);
    return response.blob();
  }

  /** The code histogram of frame `index` (missing voxels left out). */
  histogram(index) {
    const url = this.urls[index];
    if (!this.histograms.has(url) && isZarrFrame(url))
      this.histograms.set(
        url,
        zarrFrameVolume(url, HISTOGRAM_LEVEL).then(({ codes }) => codeCounts(codes)),
      );
    if (!this.histograms.has(url)) {
      this.histograms.set(
        url,
        this.fetchBlob(url).then(async (blob) => {
          const image = await imagePixels(blob);
          const { width, height } = this.size ?? image;
          if (image.width !== width || image.height !== height)
            throw new Error(
              `the frame ${url} is ${image.width}×${image.height} pixels, but dataset.json's atlas says ${width}×${height}; convert the dataset again`,
            );
          return codeHistogram(image.data);
        }),
      );
    }
    return this.histograms.get(url);
  }
}
