// The time axis of a NetCDF variable, in seconds after its first step: from a CF coordinate
// ("minutes since 2005-08-28 00:00:00", or "seconds" with PALM's origin_time), from WRF's XTIME,
// or from WRF's Times strings.

const UNIT_SECONDS = [
  [/^(s|sec|secs|second|seconds)$/i, 1],
  [/^(min|mins|minute|minutes)$/i, 60],
  [/^(h|hr|hrs|hour|hours)$/i, 3600],
  [/^(d|day|days)$/i, 86400],
];

/**
 * Parses "UNIT since DATE", or a bare UNIT ("seconds", "s": older PALM, DALES), into seconds per
 * unit and the epoch in milliseconds (NaN when there is none).
 */
export function parseTimeUnits(units) {
  const match = /^\s*(\w+)(?:\s+since\s+(.+?))?\s*$/i.exec(String(units ?? ''));
  if (!match) return null;
  const unit = UNIT_SECONDS.find(([pattern]) => pattern.test(match[1]));
  if (!unit) return null;
  return { secondsPerUnit: unit[1], epoch: match[2] === undefined ? NaN : parseDate(match[2]) };
}

const DATE =
  /^(\d{1,4})-(\d{1,2})-(\d{1,2})(?:[T_ ]\s*(\d{1,2}):(\d{1,2})(?::(\d{1,2}(?:\.\d*)?))?)?\s*(Z|UTC|GMT|[+-]\d{1,2}(?::?\d{2})?)?$/i;

/**
 * CF, WRF and PALM dates: "2010-10-26T12:00:00+00:00", "2005-08-28 00:00:00",
 * "2005-08-28_12:00:00", "2019-03-06 10:00:00 +00", "… UTC", "…Z"; no zone is UTC.
 * @returns {number} milliseconds since 1970, NaN if the text is no such date
 */
export function parseDate(text) {
  const match = DATE.exec(String(text).trim());
  if (!match) return NaN;
  const [, year, month, day, hours = 0, minutes = 0, seconds = 0, zone = 'Z'] = match;
  const date = new Date(0);
  // setUTCFullYear, because Date.UTC takes years 0–99 for 1900–1999
  date.setUTCFullYear(Number(year), Number(month) - 1, Number(day));
  date.setUTCHours(Number(hours), Number(minutes), 0, 0);
  return date.getTime() + Number(seconds) * 1000 - zoneMinutes(zone) * 60000;
}

function zoneMinutes(zone) {
  const offset = /^([+-])(\d{1,2}):?(\d{2})?$/.exec(zone);
  if (!offset) return 0;
  const minutes = Number(offset[2]) * 60 + Number(offset[3] ?? 0);
  return offset[1] === '-' ? -minutes : minutes;
}

/**
 * @returns {{ seconds: number[] | null, start: string | null, first: number | null }} seconds
 *   after the first step, or null when the file says nothing about time (the caller then uses
 *   --dt); first: the first step in seconds on the file's own axis (since its epoch, or since
 *   the run began when there is none), to order the files of a series
 */
export function timeAxisSeconds(nc, dimension, frames) {
  if (dimension === null) return { seconds: null, start: null, first: null };
  const candidates = [dimension, 'XTIME', 'time', 'Time'];
  for (const name of candidates) {
    const variable = nc.variables.get(name);
    if (!variable || variable.dimensions.length !== 1 || variable.dimensions[0] !== dimension)
      continue;
    const units = parseTimeUnits(variable.attributes.units);
    if (!units) continue;
    // PALM counts its time from the global origin_time, which older runs leave out of the units
    if (!Number.isFinite(units.epoch) && nc.attributes.origin_time !== undefined)
      units.epoch = parseDate(nc.attributes.origin_time);
    const values = Array.from(nc.read(name), Number);
    if (values.length !== frames) continue;
    const seconds = values.map((value) => (value - values[0]) * units.secondsPerUnit);
    const startMs = units.epoch + values[0] * units.secondsPerUnit * 1000;
    return {
      seconds,
      start: Number.isFinite(startMs) ? new Date(startMs).toISOString() : null,
      first: values[0] * units.secondsPerUnit,
    };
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
        first: epochs[0] / 1000,
        start: new Date(epochs[0]).toISOString(),
      };
    }
  }
  return { seconds: null, start: null, first: null };
}

function chunkStrings(characters, length) {
  const joined = Array.from(characters).join('');
  const out = [];
  for (let n = 0; n < joined.length; n += length) out.push(joined.slice(n, n + length));
  return out;
}
