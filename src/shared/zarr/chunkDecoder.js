// Decodes Zarr chunks off the page's thread: a few workers (chunkWorker.js, inlined so that a
// page embedding canyon.js needs no second file), the chunks handed round in turn. Where a page's
// policy forbids them (worker-src without blob:), later chunks are decoded in the page as in Node
// (chunkCodecs.js) and the ones in flight say why they failed.
import ChunkWorker from './chunkWorker.js?worker&inline';
import { decodeChunk } from './chunkCodecs.js';

const WORKERS = Math.min(4, Math.max(1, (globalThis.navigator?.hardwareConcurrency ?? 2) - 1));
let pool = null;
let next = 0;
let broken = false;
const pending = new Map();
let ids = 0;

function startPool() {
  pool = Array.from({ length: WORKERS }, () => {
    const worker = new ChunkWorker();
    worker.onmessage = ({ data }) => {
      const job = pending.get(data.id);
      if (!job) return;
      pending.delete(data.id);
      if (data.error) job.reject(new Error(data.error));
      else job.resolve(data.bytes);
    };
    // a worker that could not start (a page's policy): its chunks fail, later ones decode here
    worker.onerror = (event) => {
      event.preventDefault?.();
      broken = true;
      for (const [id, job] of pending) {
        pending.delete(id);
        job.reject(
          new Error(
            `${job.where}: the page could not start its chunk decoder (a worker); its policy must allow worker-src blob:`,
          ),
        );
      }
    };
    return worker;
  });
}

/** decodeChunk (chunkCodecs.js) in a worker: the chunk's bytes are handed over, not copied. */
export function decodeChunkOffThread(bytes, compressors, expected, where) {
  if (broken || typeof Worker === 'undefined')
    return decodeChunk(bytes, compressors, expected, where);
  if (!pool) startPool();
  const owned =
    bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? bytes : bytes.slice();
  const plain = compressors.map(({ name }) => ({ name }));
  return new Promise((resolve, reject) => {
    const id = ++ids;
    pending.set(id, { resolve, reject, where });
    pool[next++ % pool.length].postMessage(
      { id, bytes: owned, compressors: plain, expected, where },
      [owned.buffer],
    );
  });
}
