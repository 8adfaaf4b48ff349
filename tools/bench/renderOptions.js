// The render benchmark's options as its measurements take them (strings, as on the command line)
// and their defaults, the peer harness's (../shared/bench/peers/run.mjs) where it has them, so
// Canyon, the peer's run.mjs and the styled vtk.js page (vtkStyle.js) all draw the same frame.
export const RENDER_DEFAULTS = Object.freeze({
  size: '800x600',
  sd: '0.5',
  window: '1:255',
  opacity: '0.05',
  buildings: '1',
  frames: '10',
  style: 'opacity',
});

/** `options` over the defaults; one given as undefined takes its default. */
export function renderOptions(options) {
  const given = Object.entries(options).filter(([, value]) => value !== undefined);
  return { ...RENDER_DEFAULTS, ...Object.fromEntries(given) };
}
