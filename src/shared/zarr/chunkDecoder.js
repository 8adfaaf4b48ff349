// Decodes Zarr chunks off the page's thread: a few workers (chunkWorker.js, inlined so that a
// page embedding canyon.js needs no second file), the chunks handed round in turn. A worker says
// it is ready once its modules are in; chunks wait in the page until one is. Where none is ready
// in START_MS (a page's policy forbids workers from blob: URLs, or a worker's modules could not
// be fetched), the page decodes the chunks itself, as Node does (chunkCodecs.js): slower for
// large chunks, never stuck.
import ChunkWorker from './chunkWorker.js?worker&inline';
import { decodeChunk } from './chunkCodecs.js';

const WORKERS = Math.min(4, Math.max(1, (globalThis.navigator?.hardwareConcurrency ?? 2) - 1));
const START_MS = 5000;
let pool = null;
let inPage = false;
let turn = 0;
let ids = 0;
// chunks waiting for a ready worker, and chunks a worker is decoding (by id)
const queued = [];
const pending = new Map();

function startPool() {
  pool = Array.from({ length: WORKERS }, () => {
    const worker = new ChunkWorker();
    worker.onmessage = ({ data }) => {
      if (data.ready) {
        worker.ready = true;
        flush();
        return;
      }
      const job = pending.get(data.id);
      pending.delete(data.id);
      if (data.error) job?.reject(new Error(data.error));
      else job?.resolve(data.bytes);
    };
    worker.onerror = (event) => {
      event.preventDefault?.();
      worker.failed = true;
      if (pool.every((each) => each.failed)) decodeHere();
    };
    return worker;
  });
  setTimeout(() => pool.some((worker) => worker.ready) || decodeHere(), START_MS);
}

/** No worker could start: the queued chunks, and all later ones, are decoded in the page. */
function decodeHere() {
  if (inPage) return;
  inPage = true;
  for (const job of queued.splice(0)) run(job);
  // a worker that failed while decoding: its chunks say so (their bytes went to it)
  for (const [id, job] of pending) {
    pending.delete(id);
    job.reject(new Error(`${job.where}: the page's chunk decoder (a worker) stopped`));
  }
}

function run(job) {
  decodeChunk(job.bytes, job.compressors, job.expected, job.where).then(job.resolve, job.reject);
}

/** Hands the queued chunks to the ready workers in turn; each chunk's bytes go, not a copy. */
function flush() {
  const ready = pool.filter((worker) => worker.ready && !worker.failed);
  if (ready.length === 0) return;
  for (const job of queued.splice(0)) {
    const id = ++ids;
    pending.set(id, { resolve: job.resolve, reject: job.reject, where: job.where });
    const { bytes, compressors, expected, where } = job;
    ready[turn++ % ready.length].postMessage({ id, bytes, compressors, expected, where }, [
      bytes.buffer,
    ]);
  }
}

/** decodeChunk (chunkCodecs.js) in a worker. */
export function decodeChunkOffThread(bytes, compressors, expected, where) {
  if (inPage || typeof Worker === 'undefined')
    return decodeChunk(bytes, compressors, expected, where);
  if (!pool) startPool();
  const owned =
    bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? bytes : bytes.slice();
  const plain = compressors.map(({ name }) => ({ name }));
  return new Promise((resolve, reject) => {
    queued.push({ bytes: owned, compressors: plain, expected, where, resolve, reject });
    flush();
  });
}
