// What the panels' address keys are made of (src/app/panels/index.js says what a key is;
// urlState.js puts every panel's keys together): numbers, transfer functions as hex, windows of
// codes, each read from the query with its problem said in one readable line. Pure: no DOM.
import { POINT_COUNT } from '../shared/transferPoints.js';

export const round = (value, digits) => Number(value.toFixed(digits));

/** The key `name` holding a name as it is (variable=, with=) in `field`, null when absent. */
export function nameKey(name, field) {
  return {
    name,
    defaults: { [field]: null },
    parse(query, state) {
      if (query.get(name)) state[field] = query.get(name);
    },
    format: (state) => (state[field] ? [[name, state[field]]] : []),
  };
}

/**
 * The number `name` of the query, or undefined: absent, or not a number `check` accepts (then
 * said in `problems`, and the caller keeps its default).
 */
export function numberParam(query, name, check, problems) {
  if (!query.has(name)) return undefined;
  const value = Number(query.get(name));
  if (!Number.isFinite(value) || !check(value)) {
    problems.push(`${name}=${query.get(name)} is not usable; using the default`);
    return undefined;
  }
  return value;
}

/** 18 points [r, g, b, a] as 144 hex digits. */
export function encodePoints(points) {
  return points
    .map((point) => point.map((value) => Math.round(value).toString(16).padStart(2, '0')).join(''))
    .join('');
}

export function decodePoints(text) {
  if (!/^[0-9a-f]+$/i.test(text) || text.length !== POINT_COUNT * 8)
    throw new Error(`tf= must be ${POINT_COUNT} colours of 8 hex digits (rrggbbaa)`);
  return Array.from({ length: POINT_COUNT }, (_, n) =>
    [0, 1, 2, 3].map((c) => parseInt(text.slice(8 * n + 2 * c, 8 * n + 2 * c + 2), 16)),
  );
}

/** The transfer function `name` (tf, tf2) of the query, or null (absent, or said in problems). */
export function pointsParam(query, name, problems) {
  if (!query.has(name)) return null;
  try {
    return decodePoints(query.get(name));
  } catch (error) {
    problems.push(
      `${error.message.replace('tf=', `${name}=`)}; using the default transfer function`,
    );
    return null;
  }
}

/** A window of codes "low,high" from the query, or null (absent, or said in problems). */
export function windowParam(query, name, problems) {
  if (!query.has(name)) return null;
  const window = query.get(name).split(',').map(Number);
  if (
    window.length === 2 &&
    window.every(Number.isFinite) &&
    0 <= window[0] &&
    window[0] < window[1] &&
    window[1] <= 255
  )
    return window;
  problems.push(`${name}=${query.get(name)} is not "low,high" codes in 0..255; using the default`);
  return null;
}

/** A window of codes as the address writes it ("64,128"). */
export function windowText(window) {
  return window.map((value) => round(value, 2)).join(',');
}
