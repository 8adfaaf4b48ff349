// A word of a command line --inspect prints, quoted only where a shell would split or expand it,
// so that a suggestion pastes as it reads (ENVI-met's "… 23.06.2015.EDX", WRF's colons are fine).

/** `word` as one shell word: as it is when safe, else in single quotes. */
export function shellWord(word) {
  const text = String(word);
  if (/^[\w@%+=:,./-]+$/.test(text)) return text;
  return `'${text.replaceAll("'", "'\\''")}'`;
}
