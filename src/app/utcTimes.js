// A dataset's times as dates in UTC, for the probe's exports and its time axis: its `startTime`
// (ISO 8601 in UTC, the date of times[0]) plus each frame's seconds. Text dates are ISO 8601
// with a 'Z', every one of a list in the same form (milliseconds only when a time has them), so
// readers that infer one format for a column (pandas) read them all.

/**
 * The start time in milliseconds since 1970 (UTC), or null when the dataset has none (or it is
 * no date).
 * @param {string | null | undefined} startTime
 * @returns {number | null}
 */
export function startMilliseconds(startTime) {
  if (!startTime) return null;
  const milliseconds = Date.parse(startTime);
  return Number.isNaN(milliseconds) ? null : milliseconds;
}

/**
 * Each time (seconds after the start) as an ISO 8601 date in UTC ('2019-03-06T10:00:30Z'), or
 * null when there is no start time.
 * @param {string | null | undefined} startTime
 * @param {number[]} times
 * @returns {string[] | null}
 */
export function utcStamps(startTime, times) {
  const start = startMilliseconds(startTime);
  if (start === null) return null;
  const dates = times.map((seconds) => new Date(start + Math.round(seconds * 1000)));
  const whole = dates.every((date) => date.getUTCMilliseconds() === 0);
  return dates.map((date) =>
    whole ? date.toISOString().replace('.000Z', 'Z') : date.toISOString(),
  );
}

/**
 * The CF units of times counted from the start: 'seconds since 2019-03-06T10:00:00Z' (UDUNITS,
 * cftime and pandas read the ISO form), or 's' without a start time.
 * @param {string | null | undefined} startTime
 */
export function secondsUnits(startTime) {
  const [start] = utcStamps(startTime, [0]) ?? [];
  return start ? `seconds since ${start}` : 's';
}
