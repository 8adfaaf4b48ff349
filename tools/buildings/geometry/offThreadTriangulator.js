// Triangulates polygons for runStepsAsync: small ones here (a worker's round trip would cost
// more), large ones in one worker thread, started on first use. `close` ends it.
import { Worker } from 'node:worker_threads';
import { triangulateFlat } from './largePolygon.js';

// vertices from which a polygon is triangulated in the worker
const OFF_THREAD_VERTICES = 20000;
const SCRIPT = new URL('./triangulateWorker.js', import.meta.url);

export function offThreadTriangulator() {
  let worker = null;
  let pending = null;
  const start = () => {
    worker = new Worker(SCRIPT);
    worker.on('message', (indices) => pending?.resolve(indices));
    worker.on('error', (error) => pending?.reject(error));
  };
  return {
    async triangulate({ flat, holes }) {
      if (flat.length / 2 < OFF_THREAD_VERTICES) return triangulateFlat(flat, holes);
      if (!worker) start();
      const coordinates = Float64Array.from(flat);
      // one polygon at a time: the conversion awaits each before it reads the next building
      const indices = await new Promise((resolve, reject) => {
        pending = { resolve, reject };
        worker.postMessage({ flat: coordinates, holes }, [coordinates.buffer]);
      });
      pending = null;
      return indices;
    },
    async close() {
      await worker?.terminate();
      worker = null;
    },
  };
}
