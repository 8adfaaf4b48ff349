// What a `--var NAME=SOURCE` names: files of one of the formats in tools/formats (told apart by
// their first bytes, never by their names), and for formats with named variables the variable,
// as FILE:VARIABLE. Resolving happens once in the main thread; reading a frame happens in a
// worker, from the plain description made here.
import fs from 'node:fs';
import path from 'node:path';
import { globSync } from 'tinyglobby';
import { InputError } from '../support/InputError.js';
import { detectFormat, readHead, unknownFormatMessage } from '../formats/index.js';

const naturalOrder = new Intl.Collator('en', { numeric: true, sensitivity: 'base' }).compare;

/**
 * @param {string} name the variable's name in the dataset
 * @param {string} spec what follows NAME= in --var
 * @returns {Promise<{ name: string, kind: string, frames: any[], label: string, metadata: object }>}
 *   metadata: what the format knows before reading a frame (see tools/formats/index.js)
 */
export async function resolveSource(name, spec, options = {}) {
  const { files, variable } = sourceFiles(name, spec);
  const format = formatOfFiles(name, spec, files);
  const handle = await format.open(files, { name, spec });
  try {
    const named = format.variables(handle);
    if (named.length > 0 && variable === null) {
      throw new InputError(
        `--var ${name}=${spec}: name the NetCDF variable as FILE:VARIABLE; ${files[0]} has ` +
          named.map((v) => v.name).join(', '),
      );
    }
    if (named.length === 0 && variable !== null) {
      throw new InputError(
        `--var ${name}=${spec}: ${files[0]} (${format.name}) holds one unnamed variable; ` +
          `leave out ":${variable}"`,
      );
    }
    const metadata = format.metadata(handle, variable, options);
    return {
      name,
      kind: format.name,
      label: metadata.label,
      frames: metadata.frames,
      metadata,
    };
  } finally {
    format.close(handle);
  }
}

/**
 * The files a spec names, and the variable after the file: the spec itself when it is a file,
 * else the longest part before a ':' that is one (so "wrfout_d03_2018-07-19_10:00:00:T" is the
 * file "wrfout_d03_2018-07-19_10:00:00" and the variable "T"), else a glob, else a glob before a
 * ':' and the variable after it.
 */
function sourceFiles(name, spec) {
  const isFile = (candidate) => {
    try {
      return fs.statSync(candidate).isFile();
    } catch {
      return false;
    }
  };
  if (isFile(spec)) return { files: [spec], variable: null };
  for (let at = spec.lastIndexOf(':'); at > 0; at = spec.lastIndexOf(':', at - 1)) {
    if (isFile(spec.slice(0, at)))
      return { files: [spec.slice(0, at)], variable: spec.slice(at + 1) };
  }
  const files = globFiles(spec);
  if (files.length > 0) return { files, variable: null };
  // a glob of files with a variable: 'run/*.EDX:Air Temperature', 'wrf/wrfout_*:T'
  for (let at = spec.lastIndexOf(':'); at > 0; at = spec.lastIndexOf(':', at - 1)) {
    const matched = globFiles(spec.slice(0, at));
    if (matched.length > 0) return { files: matched, variable: spec.slice(at + 1) };
  }
  if (fs.existsSync(spec) && fs.statSync(spec).isDirectory()) {
    throw new InputError(
      `--var ${name}=${spec}: is a folder; give a glob of its files, e.g. '${spec}/*.png'`,
    );
  }
  const colon = spec.includes(':') ? ' (nor is any part before a ":" a file)' : '';
  throw new InputError(
    `--var ${name}=${spec}: no file matches${colon}; quote the glob so the shell leaves it alone`,
  );
}

/** The files a glob matches, in natural order; paths as the user wrote them (absolute or not). */
function globFiles(pattern) {
  return globSync(pattern, {
    absolute: path.isAbsolute(pattern),
    onlyFiles: true,
    expandDirectories: false,
  }).sort(naturalOrder);
}

/** The one format of all the files, from their first bytes. */
function formatOfFiles(name, spec, files) {
  let first = null;
  for (const file of files) {
    const head = readHead(file);
    const format = detectFormat(head, file);
    if (!format) {
      throw new InputError(unknownFormatMessage(file));
    }
    first ??= { format, file };
    if (format !== first.format) {
      throw new InputError(
        `--var ${name}=${spec}: matches files of different formats (${first.file}: ` +
          `${first.format.name}, ${file}: ${format.name}); narrow the glob`,
      );
    }
  }
  return first.format;
}
