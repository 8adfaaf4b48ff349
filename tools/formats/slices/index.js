// Z-slice PNG stacks, one folder per time step (folders and slices in natural order), as the seed
// paper's Madrid data. The reader itself is sliceStack.js, beside this file.
import path from 'node:path';
import { InputError } from '../../support/InputError.js';
import { readSliceStack } from './sliceStack.js';
import { printablePath } from '../../io/printable.js';

export const name = 'slices';
export const describes = 'Z-slice PNG stacks';
export const misnamed = /\.png$/i;

const PNG = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
const naturalOrder = new Intl.Collator('en', { numeric: true, sensitivity: 'base' }).compare;

export function detect(head) {
  return PNG.every((byte, n) => head[n] === byte) ? 'bytes' : null;
}

/** The files as stacks: one per folder, each with the same number of slices. */
export async function open(files) {
  const folders = new Map();
  for (const file of files) {
    const folder = path.dirname(file);
    if (!folders.has(folder)) folders.set(folder, []);
    folders.get(folder).push(file);
  }
  const stacks = [...folders.keys()].sort(naturalOrder).map((folder) => folders.get(folder));
  const levels = stacks[0].length;
  stacks.forEach((stack) => {
    if (stack.length !== levels) {
      throw new InputError(
        `${path.dirname(stack[0])}: has ${stack.length} slices but ${path.dirname(stacks[0][0])} ` +
          `has ${levels}; every time step needs the same levels`,
      );
    }
  });
  return stacks;
}

/** A stack holds one unnamed variable. */
export function variables() {
  return [];
}

export function metadata(stacks) {
  const count = stacks.reduce((sum, stack) => sum + stack.length, 0);
  return {
    label: `${count} PNG slices in ${stacks.length} folder(s)`,
    frames: stacks.map((files) => ({ kind: name, files })),
  };
}

/** A frame is its folder of slices. */
export function label(frame) {
  return printablePath(path.dirname(frame.files[0]));
}

export async function readFrame(frame, options) {
  if (!options.greyRange) {
    throw new InputError(
      `${frame.files[0]}: grey slices need the values grey 0 and 255 stand for: --range ${options.name}=LO:HI`,
    );
  }
  return readSliceStack(frame.files, options.greyRange);
}

export function close() {}
