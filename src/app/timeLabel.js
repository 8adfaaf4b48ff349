// A simulation time as the viewer labels it (the time slider, the probe): a date when
// the dataset has a start time, else hours, minutes and seconds from the start.

/** A simulation time (seconds from the start) as text, as a date when the start is known. */
export function timeLabel(seconds, startTime = null) {
  if (startTime) {
    const date = new Date(Date.parse(startTime) + seconds * 1000);
    if (!Number.isNaN(date.getTime())) return date.toISOString().replace('T', ' ').slice(0, 19);
  }
  const whole = Math.round(seconds);
  const h = Math.floor(whole / 3600);
  const m = Math.floor((whole % 3600) / 60);
  const s = whole % 60;
  return `t = ${h ? `${h} h ` : ''}${m ? `${m} min ` : ''}${s} s`;
}
