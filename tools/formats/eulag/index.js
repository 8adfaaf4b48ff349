// EULAG-style text dumps ("x y z value" lines), one file per time step, in natural order. The
// reader itself is tools/lib/eulagDump.js.
import { eulagWorkspace, readEulagDump } from '../../lib/eulagDump.js';

export const name = 'eulag';

/** Text: no NUL and no control bytes but tab, line feed and carriage return (UTF-8 passes). */
export function detect(head) {
  for (const byte of head) if (byte < 32 && byte !== 9 && byte !== 10 && byte !== 13) return null;
  return 'text';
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

let workspace = null;

export async function readFrame(frame, options) {
  workspace ??= eulagWorkspace();
  return readEulagDump(frame.file, { missing: options.missing }, workspace);
}

export function close() {}
