// The files of one --var as one series of frames (WRF writes one time per file, PALM one file
// per restart cycle: .000, .001 …): in the order of their time axes, on one grid, each time once.
import { InputError } from '../../support/InputError.js';
import { printablePath } from '../../io/printable.js';

/**
 * @param {object[]} parts the variable's description in each file (describeCfVariable)
 * @returns {{ parts: object[], times: number[] | null, startTime: string | null }} the parts in
 *   time order; times in seconds after the first frame of the first part
 */
export function orderSeries(parts) {
  if (parts.length === 1) return { parts, times: parts[0].times, startTime: parts[0].startTime };
  // on one clock: dates where every file has one, else the files' own axes (PALM's "seconds")
  const dated = parts.every((part) => part.times && part.startTime);
  const undated = parts.every((part) => part.times && part.firstTime !== null);
  const untimed = parts.find((part) => !part.times || (!dated && part.firstTime === null));
  if (!dated && !undated) {
    throw new InputError(
      `${printablePath(untimed.file)}: "${untimed.variable}" has no time axis; the files of a series are put in ` +
        'the order of theirs, so each needs one (or convert the files one at a time)',
    );
  }
  const start = (part) => (dated ? Date.parse(part.startTime) / 1000 : part.firstTime);
  const ordered = [...parts].sort((a, b) => start(a) - start(b));
  const first = ordered[0];
  const times = [];
  ordered.forEach((part, n) => {
    if (n > 0 && start(part) <= start(ordered[n - 1]) + ordered[n - 1].times.at(-1)) {
      throw new InputError(
        `${printablePath(part.file)}: its time steps overlap those of ${printablePath(ordered[n - 1].file)}; give the files ` +
          'of one run, each time step once',
      );
    }
    if (JSON.stringify(part.grid) !== JSON.stringify(first.grid)) {
      throw new InputError(
        `${printablePath(part.file)}: "${part.variable}" has the grid ${describe(part.grid)} but ${printablePath(first.file)} ` +
          `has ${describe(first.grid)}; the files of a series must share one grid`,
      );
    }
    // offsets between whole files first, so the first file's times stay exact
    const offset = start(part) - start(first);
    for (const seconds of part.times) times.push(offset + seconds);
  });
  return { parts: ordered, times, startTime: first.startTime };
}

function describe({ dimensions, spacing, origin }) {
  const list = (values) => values.map((value) => value ?? '?').join(',');
  return `${dimensions.join('×')} spacing ${list(spacing)} origin ${list(origin)}`;
}
