// The frames of a variable in the page: all fetched in the background (two at a time) so that
// playback never waits, with progress, and decoded on demand for the histogram, each by its
// frame source (src/frames/). The renderer
// reads the same URLs, which the browser then has in its cache; this keeps only whether each
// arrived (and the small histograms), not the images, so memory does not grow with the frames.
import { frameSource } from '../frames/index.js';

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
      const loading = frameSource(url).arrive(url);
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

  /** The code histogram of frame `index` (missing voxels left out), counted by its source. */
  histogram(index) {
    const url = this.urls[index];
    if (!this.histograms.has(url))
      this.histograms.set(url, frameSource(url).histogram(url, this.size));
    return this.histograms.get(url);
  }
}
