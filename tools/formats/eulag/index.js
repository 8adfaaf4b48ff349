// EULAG-style text dumps ("x y z value" lines), one file per time step, in natural order. The
// reader itself is eulagDump.js, beside this file.
import { eulagWorkspace, readEulagDump } from './eulagDump.js';
import { printablePath } from '../../io/printable.js';

export const name = 'eulag';
export const describes = 'EULAG-style text dumps (lines "x y z value")';

/**
 * Text: at most a tenth of the first bytes are control bytes other than tab, line feed and
 * carriage return (UTF-8 passes), so a dump with a stray NUL still reaches the reader, which
 * names its line, while compressed or other binary files do not.
 */
export function detect(head) {
  let control = 0;
  for (const byte of head) if (byte < 32 && byte !== 9 && byte !== 10 && byte !== 13) control++;
  return control <= head.length / 10 ? 'text' : null;
}

export async function open(files) {
  return files;
}

/** A dump holds one unnamed variable. */
export function variables() {
  return [];
}

export function metadata(files) {
  return {
    label: `${files.length} text dump(s)`,
    frames: files.map((file) => ({ kind: name, file })),
  };
}

/** A frame is its file. */
export function label(frame) {
  return printablePath(frame.file);
}

let workspace = null;

export async function readFrame(frame, options) {
  workspace ??= eulagWorkspace();
  return readEulagDump(frame.file, { missing: options.missing }, workspace);
}

export function close() {}
