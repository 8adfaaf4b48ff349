// The time axis of a NetCDF variable, in seconds after its first step: from a CF coordinate
// ("minutes since 2005-08-28 00:00:00"), from WRF's XTIME, or from WRF's Times strings.

const UNIT_SECONDS = [
  [/^(s|sec|secs|second|seconds)$/i, 1],
  [/^(min|mins|minute|minutes)$/i, 60],
  [/^(h|hr|hrs|hour|hours)$/i, 3600],
  [/^(d|day|days)$/i, 86400],
];

/** Parses "UNIT since DATE" into seconds per unit and the epoch in milliseconds (NaN if none). */
export function parseTimeUnits(units) {
  const match = /^\s*(\w+)\s+since\s+(.+?)\s*$/i.exec(String(units ?? ''));
  if (!match) return null;
  const unit = UNIT_SECONDS.find(([pattern]) => pattern.test(match[1]));
  if (!unit) return null;
  return { secondsPerUnit: unit[1], epoch: parseDate(match[2]) };
}

/** CF and WRF dates: "2010-10-26T12:00:00+00:00", "2005-08-28 00:00:00", "2005-08-28_12:00:00". */
export function parseDate(text) {
  let iso = String(text).trim().replace('_', 'T').replace(' ', 'T');
  if (/^\d{4}-\d{1,2}-\d{1,2}$/.test(iso)) iso += 'T00:00:00';
  if (!/(Z|[+-]\d\d:?\d\d)$/.test(iso)) iso += 'Z';
  iso = iso.replace(/^(\d{4})-(\d)-/, '$1-0$2-').replace(/-(\d)T/, '-0$1T');
  return Date.parse(iso);
}

/**
 * @returns {{ seconds: number[] | null, start: string | null }} seconds after the first step, or
 *   null when the file says nothing about time (the caller then uses --dt)
 */
export function timeAxisSeconds(nc, dimension, frames) {
  if (dimension === null) return { seconds: null, start: null };
  const candidates = [dimension, 'XTIME', 'time', 'Time'];
  for (const name of candidates) {
    const variable = nc.variables.get(name);
    if (!variable || variable.dimensions.length !== 1 || variable.dimensions[0] !== dimension)
      continue;
    const units = parseTimeUnits(variable.attributes.units);
    if (!units) continue;
    const values = Array.from(nc.read(name), Number);
    if (values.length !== frames) continue;
    const seconds = values.map((value) => (value - values[0]) * units.secondsPerUnit);
    const startMs = units.epoch + values[0] * units.secondsPerUnit * 1000;
    return { seconds, start: Number.isFinite(startMs) ? new Date(startMs).toISOString() : null };
  }
  const strings = nc.variables.get('Times');
  if (strings && strings.dimensions[0] === dimension) {
    const raw = nc.read('Times');
    const texts =
      typeof raw[0] === 'string' && raw[0].length > 1 ? raw : chunkStrings(raw, strings.shape[1]);
    const epochs = texts.map(parseDate);
    if (epochs.length === frames && epochs.every(Number.isFinite)) {
      return {
        seconds: epochs.map((ms) => (ms - epochs[0]) / 1000),
        start: new Date(epochs[0]).toISOString(),
      };
    }
  }
  return { seconds: null, start: null };
}

function chunkStrings(characters, length) {
  const joined = Array.from(characters).join('');
  const out = [];
  for (let n = 0; n < joined.length; n += length) out.push(joined.slice(n, n + length));
  return out;
}
