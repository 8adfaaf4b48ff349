// The vertical exaggeration of a flat domain (a WRF run 300 km wide and 15 km high is a sheet
// seen whole): the grid frame's heights stretched 1 to 50 times, the volume, buildings, wind and
// sections together, as one scale of the grid-frame Transform (sceneMarkup.js). The address keeps
// it as `exaggerate`; the camera panel owns its input, the map furniture says it on the view. The
// scene's world is stretched with it: its y is metres × exaggerate, and whatever reads a point of
// the world as grid metres divides its height by the factor.
import { numberParam, round } from './addressKeys.js';

/** The exaggerations the viewer offers. */
export const EXAGGERATION_LIMITS = { min: 1, max: 50 };

const usable = (value) => value >= EXAGGERATION_LIMITS.min && value <= EXAGGERATION_LIMITS.max;

/** The address key `exaggerate` (a factor of 1 to 50; 1, none, stays out of the address). */
export const EXAGGERATE_KEY = {
  name: 'exaggerate',
  defaults: { exaggerate: 1 },
  parse(query, state, problems) {
    state.exaggerate = numberParam(query, 'exaggerate', usable, problems) ?? state.exaggerate;
  },
  format: ({ exaggerate = 1 }) =>
    exaggerate !== 1 ? [['exaggerate', String(round(exaggerate, 2))]] : [],
};

/** An input's value as an exaggeration: clamped to the limits, 1 for what is no number. */
export function exaggerationOf(text) {
  const value = Number(text);
  if (!Number.isFinite(value) || value <= 0) return 1;
  return round(Math.min(EXAGGERATION_LIMITS.max, Math.max(EXAGGERATION_LIMITS.min, value)), 2);
}

/**
 * A camera kept on the same place of the data when the heights are stretched from `before` to
 * `after` times: its eye and target heights (the world's y) scaled alike.
 * @param {{ eye: number[], target: number[], up: number[] }} camera in the y-up world
 */
export function restretchCamera({ eye, target, up }, before, after) {
  const ratio = after / before;
  return {
    eye: [eye[0], eye[1] * ratio, eye[2]],
    target: [target[0], target[1] * ratio, target[2]],
    up,
  };
}
