// A folder written in full or not at all: files go into a hidden sibling folder, which replaces
// the target only on commit (an existing target stays untouched until then). A process that is
// interrupted calls discardAllSync, so nothing partial remains.
import fs from 'node:fs';
import path from 'node:path';
import { InputError } from './InputError.js';

const open = new Set();

export class OutputFolder {
  constructor(target) {
    this.target = path.resolve(target);
    const parent = path.dirname(this.target);
    fs.mkdirSync(parent, { recursive: true });
    if (fs.existsSync(this.target) && !fs.statSync(this.target).isDirectory()) {
      throw new InputError(`${target}: exists and is not a folder; choose another --out`);
    }
    this.partial = path.join(parent, `.${path.basename(this.target)}.partial-${process.pid}`);
    fs.rmSync(this.partial, { recursive: true, force: true });
    fs.mkdirSync(this.partial);
    open.add(this);
  }

  /** A path inside the folder being written. */
  path(...parts) {
    return path.join(this.partial, ...parts);
  }

  commit() {
    const previous = `${this.partial}.previous`;
    const existed = fs.existsSync(this.target);
    if (existed) fs.renameSync(this.target, previous);
    fs.renameSync(this.partial, this.target);
    if (existed) fs.rmSync(previous, { recursive: true, force: true });
    open.delete(this);
  }

  discard() {
    fs.rmSync(this.partial, { recursive: true, force: true });
    open.delete(this);
  }

  static discardAllSync() {
    for (const folder of [...open]) folder.discard();
  }
}
