// Worker thread of the scale benchmark's store writer (scaleStore.js): runs one task of
// scaleTasks.js and replies as the converter's workers do ({ result } or { error }), collecting
// the garbage after each frame so the process's peak RSS stays that of a frame's runs.
import { parentPort } from 'node:worker_threads';
import { collectGarbage } from '../support/collectGarbage.js';
import { SCALE_TASKS } from './scaleTasks.js';

parentPort.on('message', async (task) => {
  try {
    const result = await SCALE_TASKS[task.type](task);
    collectGarbage();
    parentPort.postMessage({ result, warnings: [] });
  } catch (error) {
    parentPort.postMessage({
      error: { message: error.message, name: error.name, stack: error.stack },
    });
  }
});
