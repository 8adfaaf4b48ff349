// The worker that decodes Zarr chunks for a page (chunkDecoder.js), so that a large or hostile
// chunk never holds the page's thread: it says { ready } once loaded, then answers each chunk
// with { id, bytes } or { id, error }.
import { decodeChunk } from './chunkCodecs.js';

self.onmessage = async ({ data: { id, bytes, compressors, expected, where } }) => {
  try {
    const decoded = await decodeChunk(bytes, compressors, expected, where);
    const owned =
      decoded.byteOffset === 0 && decoded.byteLength === decoded.buffer.byteLength
        ? decoded
        : decoded.slice();
    self.postMessage({ id, bytes: owned }, [owned.buffer]);
  } catch (error) {
    self.postMessage({ id, error: error.message });
  }
};

// its modules are in: the page may hand it chunks
self.postMessage({ ready: true });
