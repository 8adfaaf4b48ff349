// The viewer's shareable state in the page address, so that a link reopens the same view:
// dataset, variable, time (frame index plus blend, "t=3.5"), transfer function (18 points as
// hex RGBA), window, global opacity, light factor, camera (eye, target, up in the world frame)
// hidden layers, the wind's seeding, the sections, a second variable drawn with the first (with
// its own function and window), and how the volume is drawn (style, and an isosurface's value). Defaults are left out of the address. Pure: no DOM.
import { DEFAULT_WINDOW, POINT_COUNT } from '../shared/transferPoints.js';
import { VIEW_STYLES } from '../shared/viewStyles.js';

export const DEFAULT_STATE = Object.freeze({
  dataset: 'datasets/sample/',
  variable: null,
  time: 0,
  points: null,
  window: DEFAULT_WINDOW,
  opacity: 0.3,
  light: 1,
  camera: null,
  hidden: [],
  // the wind's seeding: kind (plane, grid, random), height (m), count, separation (voxels)
  seeding: null,
  // the horizontal section's height above the ground (m), or null when none is shown
  section: null,
  // the vertical section: { axis: 'x' | 'y', at: metres from the grid origin }, or null
  vsection: null,
  // a second scalar variable drawn over the first in the same volume, or null
  second: null,
  secondPoints: null,
  secondWindow: DEFAULT_WINDOW,
  // how the volume is drawn (a key of VIEW_STYLES), and the isosurface's value in units
  style: 'opacity',
  iso: null,
  // the ranges of a Zarr store's variables, { NAME: [low, high] } (range=NAME:LO:HI, repeated)
  ranges: {},
});

const SEEDINGS = ['plane', 'grid', 'random'];
/**
 * What the viewer integrates at most for a link (its wind inputs allow the same): an address
 * asking for more is capped, with a warning, so a shared link cannot freeze the page.
 */
export const SEEDING_LIMITS = Object.freeze({
  height: [0, 1000],
  count: [1, 2000],
  separation: [1, 50],
});

const round = (value, digits) => Number(value.toFixed(digits));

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

/** The query string (without '?') of a state; defaults are omitted. */
export function stateToQuery(state) {
  const query = new URLSearchParams();
  if (state.dataset && state.dataset !== DEFAULT_STATE.dataset) query.set('dataset', state.dataset);
  if (state.variable) query.set('variable', state.variable);
  if (state.time) query.set('t', String(round(state.time, 3)));
  if (state.points) query.set('tf', encodePoints(state.points));
  if (state.window && state.window.join() !== DEFAULT_STATE.window.join())
    query.set('window', state.window.map((v) => round(v, 2)).join(','));
  if (state.style && state.style !== DEFAULT_STATE.style) query.set('style', state.style);
  if (state.style === 'iso' && Number.isFinite(state.iso)) query.set('iso', String(state.iso));
  for (const [name, [low, high]] of Object.entries(state.ranges ?? {}))
    query.append('range', `${name}:${low}:${high}`);
  if (state.second) query.set('with', state.second);
  if (state.second && state.secondPoints) query.set('tf2', encodePoints(state.secondPoints));
  if (state.second && state.secondWindow?.join() !== DEFAULT_STATE.window.join())
    query.set('window2', state.secondWindow.map((v) => round(v, 2)).join(','));
  if (state.opacity !== DEFAULT_STATE.opacity)
    query.set('opacity', String(round(state.opacity, 3)));
  if (state.light !== DEFAULT_STATE.light) query.set('light', String(round(state.light, 3)));
  if (state.camera)
    query.set(
      'camera',
      [...state.camera.eye, ...state.camera.target, ...state.camera.up]
        .map((v) => round(v, 3))
        .join(','),
    );
  if (state.hidden?.length) query.set('hide', state.hidden.join(','));
  if (state.seeding) {
    const { kind, height, count, separation } = state.seeding;
    query.set('seeds', [kind, height, count, separation].join(','));
  }
  if (state.section !== null && state.section !== undefined)
    query.set('section', String(round(state.section, 2)));
  if (state.vsection)
    query.set('vsection', `${state.vsection.axis}:${round(state.vsection.at, 2)}`);
  return query.toString();
}

/**
 * The state in a query string, over the defaults. Values that do not parse are reported in
 * `problems` (one readable line each) and left at their defaults, so a damaged link still opens.
 */
export function queryToState(search) {
  const query = new URLSearchParams(search);
  const state = { ...DEFAULT_STATE, hidden: [], ranges: {} };
  const problems = [];
  const number = (name, check) => {
    if (!query.has(name)) return undefined;
    const value = Number(query.get(name));
    if (!Number.isFinite(value) || !check(value)) {
      problems.push(`${name}=${query.get(name)} is not usable; using the default`);
      return undefined;
    }
    return value;
  };
  if (query.get('dataset')) state.dataset = query.get('dataset').replace(/\/?$/, '/');
  if (query.get('variable')) state.variable = query.get('variable');
  state.time = number('t', (v) => v >= 0) ?? state.time;
  state.opacity = number('opacity', (v) => v >= 0 && v <= 10) ?? state.opacity;
  state.light = number('light', (v) => v >= 0 && v <= 10) ?? state.light;
  if (query.get('with')) state.second = query.get('with');
  state.ranges = {};
  for (const text of query.getAll('range')) {
    const [name, low, high] = text.split(':');
    if (name && Number(low) < Number(high)) state.ranges[name] = [Number(low), Number(high)];
    else
      problems.push(
        `range=${text} is not NAME:LOW:HIGH with LOW < HIGH; the first frame's is used`,
      );
  }
  if (query.has('style')) {
    if (query.get('style') in VIEW_STYLES) state.style = query.get('style');
    else
      problems.push(
        `style=${query.get('style')} is not one of ${Object.keys(VIEW_STYLES).join(', ')}; drawing it translucent`,
      );
  }
  state.iso = number('iso', () => true) ?? state.iso;
  const points = (name) => {
    if (!query.has(name)) return null;
    try {
      return decodePoints(query.get(name));
    } catch (error) {
      problems.push(
        `${error.message.replace('tf=', `${name}=`)}; using the default transfer function`,
      );
      return null;
    }
  };
  state.points = points('tf');
  state.secondPoints = points('tf2');
  state.window = windowOf(query, 'window', problems) ?? state.window;
  state.secondWindow = windowOf(query, 'window2', problems) ?? state.secondWindow;
  if (query.has('camera')) {
    const values = query.get('camera').split(',').map(Number);
    const camera = {
      eye: values.slice(0, 3),
      target: values.slice(3, 6),
      up: values.slice(6, 9),
    };
    if (values.length !== 9 || !values.every(Number.isFinite))
      problems.push(`camera= needs 9 numbers (eye, target, up); using the overview`);
    else if (!cameraLooks(camera))
      problems.push(
        'camera= has its eye on its target, or an up along the view (or none); using the overview',
      );
    else state.camera = camera;
  }
  if (query.get('hide')) state.hidden = query.get('hide').split(',').filter(Boolean);
  if (query.has('seeds')) {
    const [kind, ...numbers] = query.get('seeds').split(',');
    const [height, count, separation] = numbers.map(Number);
    if (SEEDINGS.includes(kind) && height >= 0 && count >= 1 && separation > 0) {
      state.seeding = { kind, height, count, separation };
      for (const [name, [low, high]] of Object.entries(SEEDING_LIMITS)) {
        const value = state.seeding[name];
        const capped = Math.min(high, Math.max(low, value));
        if (capped === value) continue;
        state.seeding[name] = capped;
        problems.push(
          `seeds: ${name} ${value} is beyond the viewer's ${low}..${high}; using ${capped}`,
        );
      }
    } else
      problems.push(
        `seeds=${query.get('seeds')} is not "kind,height,count,separation" (kind plane, grid or random); using the default seeding`,
      );
  }
  if (query.has('section')) {
    const height = Number(query.get('section'));
    if (query.get('section') !== '' && Number.isFinite(height) && height >= 0)
      state.section = height;
    else problems.push(`section=${query.get('section')} is not a height in metres ≥ 0; no section`);
  }
  if (query.has('vsection')) {
    const [axis, at] = query.get('vsection').split(':');
    if (['x', 'y'].includes(axis) && at !== '' && Number(at) >= 0)
      state.vsection = { axis, at: Number(at) };
    else
      problems.push(
        `vsection=${query.get('vsection')} is not "x:METRES" or "y:METRES"; no vertical section`,
      );
  }
  return { state, problems };
}

/** A window of codes "low,high" from the query, or null (absent, or reported in problems). */
function windowOf(query, name, problems) {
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

/** Whether a camera can look: its eye off its target, and an up that is not along the view. */
function cameraLooks({ eye, target, up }) {
  const view = eye.map((e, n) => target[n] - e);
  const length = Math.hypot(...view);
  const upLength = Math.hypot(...up);
  if (!(length > 0) || !(upLength > 0)) return false;
  const cross = [
    view[1] * up[2] - view[2] * up[1],
    view[2] * up[0] - view[0] * up[2],
    view[0] * up[1] - view[1] * up[0],
  ];
  return Math.hypot(...cross) > 1e-6 * length * upLength;
}
