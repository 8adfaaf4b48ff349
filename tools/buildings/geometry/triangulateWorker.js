// Worker thread triangulating large polygons for the buildings conversion, so that the main
// thread stays free to act on Ctrl-C and SIGTERM however long one footprint takes.
import { parentPort } from 'node:worker_threads';
import { triangulateFlat } from './largePolygon.js';

parentPort.on('message', ({ flat, holes }) => {
  const indices = Uint32Array.from(triangulateFlat(flat, holes));
  parentPort.postMessage(indices, [indices.buffer]);
});
