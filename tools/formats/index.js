// The converter's input formats, one folder each, listed here once. A format module exports
//   name                      the frame kind it reads ('netcdf', 'slices', 'envimet', 'eulag')
//   describes                 what it reads, in a few words, for the message on a file of no
//                             format ("Z-slice PNG stacks")
//   detect(head, file)        'bytes' when the file's first bytes are its signature, 'text' when
//                             they are plausible text for it, else null; never by the extension
//   misnamed                  optional: names that promise this format; a file so named whose
//                             bytes match no format is given to it, to be reported as broken
//                             (a garbage "s0.png" is an unreadable PNG, not a text dump)
//   open(files, context)      a handle on the files of one --var (a glob: one per time step)
//   variables(handle)         [{ name, dimensions, shape, units }]: what FILE:VARIABLE may name
//   metadata(handle, variable, options)
//                             { label, frames } and, where the format knows them before reading
//                             a frame, units, longName, grid, times, startTime and notes (lines
//                             for the log); frames are plain data ({ kind: name, … }) that a
//                             worker reads
//   label(frame)              a frame as a message names it (its file, folder or time step),
//                             printable (printablePath)
//   readFrame(frame, options) in a worker: { values (voxel order, NaN missing), grid, points,
//                             bytes, min, max, missing }
//   readFrameBands(frame, options, onBand)
//                             optional, in a worker: the frame in bands of levels, reading only
//                             those: onBand(values, k0, k1) gets levels k0 … k1 - 1 (voxel order,
//                             NaN missing; the array may be reused), in order, and the call
//                             resolves to { grid, points, bytes }. Formats without it are read
//                             whole through readFrame
//   close(handle)
//   summary(handle)           optional, for --inspect: { format (its version), dimensions }
// Adding a format is a folder and a line below.
import fs from 'node:fs';
import { InputError } from '../support/InputError.js';
import * as netcdf from './netcdf/index.js';
import * as slices from './slices/index.js';
import * as eulag from './eulag/index.js';
import * as envimet from './envimet/index.js';

export const FORMATS = [netcdf, slices, envimet, eulag];

const HEAD_BYTES = 512;

/** The first bytes of a file (fewer for a shorter file). */
export function readHead(file) {
  let fd;
  try {
    fd = fs.openSync(file, 'r');
  } catch (error) {
    throw new InputError(`${file}: cannot open (${error.code}); check the path`);
  }
  try {
    const head = Buffer.alloc(HEAD_BYTES);
    return head.subarray(0, fs.readSync(fd, head, 0, HEAD_BYTES, 0));
  } finally {
    fs.closeSync(fd);
  }
}

/** The format of a file from its first bytes (see above), or null. */
export function detectFormat(head, file) {
  const answers = FORMATS.map((format) => format.detect(head, file));
  return (
    FORMATS[answers.indexOf('bytes')] ??
    FORMATS.find((format) => format.misnamed?.test(file)) ??
    FORMATS[answers.indexOf('text')] ??
    null
  );
}

/** The format that reads frames of a kind. */
export function formatNamed(name) {
  const format = FORMATS.find((candidate) => candidate.name === name);
  if (!format) throw new Error(`no input format "${name}"`);
  return format;
}

/** A frame as a message names it, in the words of its format. */
export function frameLabel(frame) {
  return formatNamed(frame.kind).label(frame);
}

/** What to tell a user whose file is of no format: what Canyon reads instead. */
export function unknownFormatMessage(file) {
  const formats = new Intl.ListFormat('en', { type: 'conjunction' });
  return (
    `${file}: unknown format (its first bytes match none Canyon knows); Canyon reads ` +
    formats.format(FORMATS.map((format) => format.describes))
  );
}
