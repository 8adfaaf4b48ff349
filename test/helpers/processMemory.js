// The resident memory of a process and all its descendants (a browser: its renderers and GPU
// process), sampled every few milliseconds, so a test can bound what a page allocated at its peak.
// Linux only (/proc); elsewhere `supported` is false.
import fs from 'node:fs';

export const supported = fs.existsSync('/proc/self/status');

function children() {
  const parents = new Map();
  for (const name of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(name)) continue;
    try {
      const stat = fs.readFileSync(`/proc/${name}/stat`, 'utf8');
      // the parent's pid is the 2nd field after the command (in parentheses, which may hold spaces)
      const parent = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      if (!parents.has(parent)) parents.set(parent, []);
      parents.get(parent).push(Number(name));
    } catch {
      // a process that ended while listed
    }
  }
  return parents;
}

/** The pids of `root` and its descendants. */
export function processTree(root) {
  const parents = children();
  const tree = [root];
  for (let n = 0; n < tree.length; n++) tree.push(...(parents.get(tree[n]) ?? []));
  return tree;
}

function residentBytes(pids) {
  let total = 0;
  for (const pid of pids) {
    try {
      const match = /VmRSS:\s+(\d+) kB/.exec(fs.readFileSync(`/proc/${pid}/status`, 'utf8'));
      if (match) total += Number(match[1]) * 1024;
    } catch {
      // ended
    }
  }
  return total;
}

/**
 * Starts sampling the memory of `root`'s tree (its members listed again every 250 ms, as a
 * browser starts renderers); stop() returns { start, peak } in bytes.
 */
export function watchMemory(root, every = 15) {
  let pids = processTree(root);
  const start = residentBytes(pids);
  let peak = start;
  const sample = setInterval(() => (peak = Math.max(peak, residentBytes(pids))), every);
  const relist = setInterval(() => (pids = processTree(root)), 250);
  return {
    stop() {
      clearInterval(sample);
      clearInterval(relist);
      peak = Math.max(peak, residentBytes(pids));
      return { start, peak };
    },
  };
}
