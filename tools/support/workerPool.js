// A fixed pool of worker threads running one script; tasks are queued and each resolves with the
// worker's reply. The first failure rejects its task; `close` ends every worker. A reply may
// carry warning lines, which go to `warn` as they come (stderr unless the owner passes its own).
// `WorkerPool.closeAll` ends the workers of every pool still open: a signal's handler stops them
// before it removes the folder they write into.
import { Worker } from 'node:worker_threads';
import os from 'node:os';

const live = new Set();

export class WorkerPool {
  constructor(script, size = os.availableParallelism(), { warn = warnOnStderr } = {}) {
    live.add(this);
    this.warn = warn;
    this.queue = [];
    this.idle = [];
    this.workers = [];
    for (let n = 0; n < size; n++) {
      const worker = new Worker(script);
      worker.unref();
      worker.on('message', (reply) => this.#settle(worker, reply));
      worker.on('error', (error) =>
        this.#settle(worker, { error: { message: error.message, stack: error.stack } }),
      );
      this.workers.push(worker);
      this.idle.push(worker);
    }
  }

  run(task) {
    return new Promise((resolve, reject) => {
      this.queue.push({ task, resolve, reject });
      this.#next();
    });
  }

  #next() {
    while (this.idle.length > 0 && this.queue.length > 0) {
      const worker = this.idle.pop();
      const job = this.queue.shift();
      worker.job = job;
      worker.postMessage(job.task);
    }
  }

  #settle(worker, reply) {
    const job = worker.job;
    worker.job = null;
    this.idle.push(worker);
    for (const line of reply.warnings ?? []) this.warn(line);
    if (job) {
      if (reply.error) job.reject(Object.assign(new Error(reply.error.message), reply.error));
      else job.resolve(reply.result);
    }
    this.#next();
  }

  async close() {
    live.delete(this);
    await Promise.all(this.workers.map((worker) => worker.terminate()));
  }

  /** Ends every open pool's workers: once it resolves, none of them runs any more. */
  static async closeAll() {
    await Promise.all([...live].map((pool) => pool.close()));
  }
}

function warnOnStderr(line) {
  // a terminal may show a progress bar on the current line: clear it first
  process.stderr.write(`${process.stderr.isTTY ? '\r\x1b[K' : ''}${line}\n`);
}
