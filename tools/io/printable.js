// Text from a user's file, made safe to quote in a message: control bytes (and DEL, C1) written
// as \xNN, so that a binary file named by mistake does not put raw bytes on the terminal.

/** `text` with control characters escaped, cut to `limit` characters (… marks a cut). */
export function printable(text, limit = 80) {
  const cut = text.length > limit ? `${text.slice(0, limit)}…` : text;
  return cut.replace(
    // eslint-disable-next-line no-control-regex -- matching control characters is the point
    /[\x00-\x1f\x7f-\x9f]/g,
    (c) => `\\x${c.charCodeAt(0).toString(16).padStart(2, '0')}`,
  );
}

/** Whether bytes look binary rather than text: a NUL, or control bytes other than tab/CR/LF. */
export function looksBinary(bytes) {
  for (const byte of bytes)
    if (byte === 0 || (byte < 32 && byte !== 9 && byte !== 10 && byte !== 13) || byte === 127)
      return true;
  return false;
}

/**
 * A path name (or another name a user chose) as a message shows it, whole: control characters
 * as \xNN and double quotes as \", so that a name can neither break the line nor end a quote.
 */
export function printablePath(name) {
  return printable(String(name), Infinity).replaceAll('"', '\\"');
}
