// A dataset folder written in full or not at all, without ever destroying what Canyon did not
// write. Files go into a hidden sibling folder (.NAME.partial-PID), which replaces the target on
// commit. The target must be absent, empty or an earlier Canyon dataset: its files that the old
// dataset.json names are Canyon's and give way to the new ones; every other file (a user's notes,
// a thesis) is moved into the new folder, never deleted. Interrupted runs are undone by
// discardAllSync (signals) or, when the process died, by the next run on the same target.
import fs from 'node:fs';
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { checkDatasetClaims } from '../convert/conversionLimits.js';
import { printablePath } from './printable.js';
import {
  DATASET_FILE,
  DATASET_FORMAT,
  datasetFiles,
  isDatasetPath,
} from '../../src/shared/dataset/contract.js';

const open = new Set();

export class OutputFolder {
  /**
   * @param {string} target the dataset folder (--out)
   * @param {{ inputs?: string[], warn?: (line: string) => void }} [options] inputs: paths the
   *   conversion reads, none of which may lie inside the target
   */
  constructor(target, { inputs = [], warn = () => {} } = {}) {
    this.given = target;
    this.target = path.resolve(target);
    this.warn = warn;
    checkTarget(target, this.target);
    const parent = path.dirname(this.target);
    try {
      fs.mkdirSync(parent, { recursive: true });
      fs.accessSync(parent, fs.constants.W_OK);
    } catch (error) {
      throw new InputError(
        `--out ${printablePath(target)}: cannot write in ${printablePath(parent)} ` +
          `(${error.code}); choose another --out`,
      );
    }
    // one converter at a time: nothing below is looked at before the lock is ours
    this.lock = takeLock(target, this.target);
    try {
      recoverStale(this.target, warn);
      this.previous = canyonFiles(target, this.target);
      refuseInputsInside(this.target, inputs, target);
      this.partial = siblingPath(this.target, 'partial', process.pid);
      fs.rmSync(this.partial, { recursive: true, force: true });
      fs.mkdirSync(this.partial);
    } catch (error) {
      releaseLock(this.lock);
      throw error;
    }
    open.add(this);
  }

  /** A path inside the folder being written. */
  path(...parts) {
    return path.join(this.partial, ...parts);
  }

  /** The files of the dataset already in the target (relative paths), or null. */
  get previousFiles() {
    return this.previous;
  }

  commit() {
    // a signal being handled: the folder is about to be discarded, never put in place
    if (interrupted)
      throw Object.assign(new Error('interrupted: the dataset is not put in place'), {
        name: 'Interrupted',
      });
    const aside = siblingPath(this.target, 'previous', process.pid);
    const existed = fs.existsSync(this.target);
    if (existed) fs.renameSync(this.target, aside);
    fs.renameSync(this.partial, this.target);
    open.delete(this);
    try {
      if (existed) mergeAside(aside, this.target, new Set(this.previous ?? []), this.warn);
    } finally {
      releaseLock(this.lock);
    }
  }

  discard() {
    // (retried: a writer that was just stopped may have left a file being made)
    fs.rmSync(this.partial, { recursive: true, force: true, maxRetries: 5, retryDelay: 20 });
    open.delete(this);
    releaseLock(this.lock);
  }

  /** From now on no folder is committed (a signal: discardAllSync follows). */
  static interrupt() {
    interrupted = true;
  }

  static discardAllSync() {
    for (const folder of [...open]) folder.discard();
  }
}

let interrupted = false;
process.on('exit', releaseAllLocks);

/**
 * Takes the lock beside the target (.NAME.lock: the holder's pid and start time), made whole
 * and at once (a hard link of a written file, which fails where one exists). A lock whose
 * process is dead is taken over; a live one is refused, naming its holder; a file of that name
 * that is no lock is left as it is and refused.
 */
function takeLock(given, target) {
  const lock = path.join(path.dirname(target), `.${path.basename(target)}.lock`);
  const mine = `${lock}.${process.pid}`;
  const holder = `${JSON.stringify({ pid: process.pid, started: new Date().toISOString() })}\n`;
  fs.writeFileSync(mine, holder);
  try {
    for (let attempt = 0; attempt < 3; attempt++) {
      try {
        createLock(mine, lock, holder);
        return { file: lock, pid: process.pid };
      } catch (error) {
        if (error.code !== 'EEXIST') throw lockError(given, lock, error);
      }
      const text = readText(lock);
      const other = parseLock(text);
      if (other && isAlive(other.pid))
        throw new InputError(
          `--out ${printablePath(given)}: another conversion (process ${other.pid}, started ` +
            `${printablePath(other.started)}) is writing it; wait for it to end or choose another ` +
            `--out (nothing was changed). If no conversion runs, remove ${printablePath(lock)}`,
        );
      // a file of that name that is no lock is someone's: never removed
      if (text !== null && !other)
        throw new InputError(
          `--out ${printablePath(given)}: ${printablePath(lock)} is there and is not a Canyon ` +
            'lock; move it, or choose another --out (nothing was changed)',
        );
      // its holder is dead: taken over, unless it changed meanwhile
      if (text !== null && readText(lock) === text) fs.rmSync(lock, { force: true });
    }
    throw lockError(given, lock, { code: 'EEXIST' });
  } finally {
    fs.rmSync(mine, { force: true });
  }
}

/** The lock made from `mine` (a hard link), or written exclusively where links are not made. */
function createLock(mine, lock, holder) {
  try {
    fs.linkSync(mine, lock);
  } catch (error) {
    if (!['EPERM', 'ENOTSUP', 'EOPNOTSUPP', 'ENOSYS', 'EXDEV'].includes(error.code)) throw error;
    fs.writeFileSync(lock, holder, { flag: 'wx' });
  }
}

function lockError(given, lock, error) {
  return new InputError(
    `--out ${printablePath(given)}: cannot take the lock ${printablePath(lock)} (${error.code}); ` +
      'choose another --out',
  );
}

function readText(file) {
  try {
    return fs.readFileSync(file, 'utf8');
  } catch {
    return null;
  }
}

function parseLock(text) {
  try {
    const lock = JSON.parse(text);
    return Number.isInteger(lock?.pid) && lock.pid > 0 ? lock : null;
  } catch {
    return null;
  }
}

/** Removes a lock this process holds (not one a later converter took over). */
function releaseLock(lock) {
  if (!lock || lock.released) return;
  lock.released = true;
  if (parseLock(readText(lock.file))?.pid === lock.pid) fs.rmSync(lock.file, { force: true });
}

/** At exit (an uncaught error too), the locks of the folders still open. */
function releaseAllLocks() {
  for (const folder of open) releaseLock(folder.lock);
}

function siblingPath(target, kind, pid) {
  return path.join(path.dirname(target), `.${path.basename(target)}.${kind}-${pid}`);
}

function checkTarget(given, target) {
  const parent = path.dirname(target);
  if (parent === target)
    throw new InputError(
      `--out ${printablePath(given)}: is the root folder; choose a folder for the dataset`,
    );
  let stat;
  try {
    stat = fs.lstatSync(target);
  } catch (error) {
    if (error.code === 'ENOENT') return;
    throw new InputError(
      `--out ${printablePath(given)}: cannot look at it (${error.code}); choose another --out`,
    );
  }
  if (stat.isSymbolicLink())
    throw new InputError(
      `--out ${printablePath(given)}: is a symbolic link; give the folder it points to`,
    );
  if (!stat.isDirectory())
    throw new InputError(
      `--out ${printablePath(given)}: exists and is not a folder; choose another --out`,
    );
  if (fs.statSync(parent).dev !== stat.dev)
    throw new InputError(
      `--out ${printablePath(given)}: is a mount point; choose a folder inside it`,
    );
}

/**
 * The files Canyon wrote in an existing target (what its dataset.json names), null when the target
 * is absent or empty; refuses a folder holding anything else but no Canyon dataset.
 */
function canyonFiles(given, target) {
  if (!fs.existsSync(target)) return null;
  const entries = fs.readdirSync(target);
  if (entries.length === 0) return null;
  let dataset = null;
  try {
    dataset = JSON.parse(fs.readFileSync(path.join(target, DATASET_FILE), 'utf8'));
  } catch {
    // not a dataset: refused below
  }
  if (dataset?.format !== DATASET_FORMAT) {
    const shown =
      entries.slice(0, 5).map(printablePath).join(', ') +
      (entries.length > 5 ? `, … (${entries.length} in all)` : '');
    throw new InputError(
      `--out ${printablePath(given)}: holds ${shown} and no Canyon dataset.json; Canyon writes only into an empty ` +
        'or new folder, or over an earlier Canyon dataset. Choose another --out (nothing was changed)',
    );
  }
  // (before listing them: a damaged one may claim 10^53 bricks)
  checkDatasetClaims(dataset, path.join(given, DATASET_FILE));
  // a damaged dataset.json still tells which files are Canyon's, as far as it can
  let named = [DATASET_FILE];
  try {
    named = datasetFiles(dataset);
  } catch {
    // keep only dataset.json as Canyon's
  }
  return named.filter((file) => typeof file === 'string' && isDatasetPath(file));
}

function refuseInputsInside(target, inputs, given) {
  const inside = (file) => {
    let real;
    try {
      real = fs.realpathSync(file);
    } catch {
      real = path.resolve(file);
    }
    let realTarget = target;
    try {
      realTarget = fs.realpathSync(target);
    } catch {
      // a new folder holds nothing yet
    }
    const relative = path.relative(realTarget, real);
    return relative === '' || (!relative.startsWith('..') && !path.isAbsolute(relative));
  };
  const input = inputs.find(inside);
  if (input)
    throw new InputError(
      `--out ${printablePath(given)}: holds the input ${printablePath(input)}; write the dataset to another folder, so the ` +
        'input is never replaced',
    );
}

/**
 * Moves what the user put into the old folder (`aside`) into the new one and removes Canyon's old
 * files; a user file whose path the new dataset now uses is kept beside it as NAME.kept.
 */
function mergeAside(aside, target, canyon, warn) {
  // dataset.json last: while it is there, a crash here can be finished by the next run
  const files = walk(aside).sort((a, b) => (a === DATASET_FILE) - (b === DATASET_FILE));
  for (const relative of files) {
    const from = path.join(aside, relative);
    const slashed = relative.split(path.sep).join('/');
    if (canyon.has(slashed)) {
      fs.rmSync(from, { force: true });
      continue;
    }
    let to = path.join(target, relative);
    if (fs.existsSync(to)) {
      to = `${to}.kept`;
      const shown = printablePath(slashed);
      warn(`warning: kept your ${shown} as ${shown}.kept (the new dataset writes ${shown})`);
    }
    fs.mkdirSync(path.dirname(to), { recursive: true });
    fs.renameSync(from, to);
  }
  removeEmptyFolders(aside);
  if (fs.existsSync(aside))
    warn(
      `warning: ${printablePath(aside)} still holds files that could not be moved; look at them before deleting it`,
    );
}

/** Every file (not folder) below `root`, as paths relative to it. */
function walk(root, relative = '') {
  const files = [];
  for (const entry of fs.readdirSync(path.join(root, relative), { withFileTypes: true })) {
    const child = path.join(relative, entry.name);
    if (entry.isDirectory()) files.push(...walk(root, child));
    else files.push(child);
  }
  return files;
}

function removeEmptyFolders(folder) {
  for (const entry of fs.readdirSync(folder, { withFileTypes: true }))
    if (entry.isDirectory()) removeEmptyFolders(path.join(folder, entry.name));
  if (fs.readdirSync(folder).length === 0) fs.rmdirSync(folder);
}

/**
 * Undoes what a dead converter left beside the target: its partial folder (only Canyon's files)
 * goes; an old dataset it had set aside comes back, or, when the new one was already in place, is
 * merged into it as a commit would have.
 */
function recoverStale(target, warn) {
  const parent = path.dirname(target);
  if (!fs.existsSync(parent)) return;
  const prefix = `.${path.basename(target)}.`;
  for (const name of fs.readdirSync(parent)) {
    const match = /^(partial|previous)-(\d+)$/.exec(
      name.startsWith(prefix) ? name.slice(prefix.length) : '',
    );
    if (!match || isAlive(Number(match[2]))) continue;
    const stale = path.join(parent, name);
    if (match[1] === 'partial') {
      fs.rmSync(stale, { recursive: true, force: true });
      warn(
        `note: removed ${printablePath(stale)}, left by an interrupted conversion (process ${match[2]})`,
      );
    } else if (!fs.existsSync(target)) {
      fs.renameSync(stale, target);
      warn(
        `note: restored ${printablePath(target)} from ${printablePath(stale)}, set aside by an interrupted conversion`,
      );
    } else {
      mergeAside(stale, target, new Set(canyonFiles(stale, stale) ?? []), warn);
      warn(
        `note: finished replacing ${printablePath(target)}, left half done by an interrupted conversion`,
      );
    }
  }
}

function isAlive(pid) {
  if (pid === process.pid) return false;
  try {
    process.kill(pid, 0);
    return true;
  } catch (error) {
    return error.code === 'EPERM';
  }
}
