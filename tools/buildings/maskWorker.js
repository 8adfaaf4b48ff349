// Worker thread of `--buildings mask`: decodes the dataset's frame and makes the blocks, off the
// main thread (see maskSource.js).
import { parentPort, workerData } from 'node:worker_threads';
import { maskBlocks } from './maskSource.js';

try {
  const result = maskBlocks(workerData);
  parentPort.postMessage({ result }, [result.heights.buffer]);
} catch (error) {
  parentPort.postMessage({
    error: { name: error.name, message: error.message, stack: error.stack },
  });
}
