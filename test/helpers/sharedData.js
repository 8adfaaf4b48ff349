// The real data in ../shared/data (see its SOURCES.md). Tests that read it skip, saying why, when
// the folder is absent (a user's fresh clone).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPOSITORY = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const SHARED_DATA = path.resolve(REPOSITORY, '../shared/data');

/** The absolute path of a shared data file, and a skip message when it is missing. */
export function sharedData(relative) {
  const file = path.join(SHARED_DATA, relative);
  const present = fs.existsSync(file);
  return { file, skip: present ? false : `needs ../shared/data/${relative} (absent here)` };
}
