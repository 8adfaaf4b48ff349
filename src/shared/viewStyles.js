// How the viewer draws its volume (the address's `style`): each a composition of the X3D volume
// styles around the variable's opacity map (id `style`, the transfer function the editor sets),
// so that every choice shares the editor, the legend and the global opacity:
//   opacity  the opacity map alone (translucent; the seed paper's picture)
//   shaded   the opacity map lit by the scene's lights on the gradient (ShadedVolumeStyle)
//   mip      the maximum along each ray, coloured through the opacity map (ProjectionVolumeStyle)
//   iso      the isosurface at a value in the variable's units, coloured by the opacity map at
//            that value and lit (IsoSurfaceVolumeData)
// A second variable (BlendedVolumeStyle over the first) goes with the opacity and shaded ones.
import { FIRST_CODE, LAST_CODE } from './valueEncoding.js';

export const VIEW_STYLES = Object.freeze({
  opacity: 'translucent',
  shaded: 'shaded',
  mip: 'maximum along the ray (MIP)',
  iso: 'isosurface',
});

/** Whether a view style draws a second variable over the first. */
export const blendsSecond = (style) => style === 'opacity' || style === 'shaded';

/** The normalised code (0..1, as the texture holds it) of a physical value, not rounded. */
export function valueToCode(value, [low, high]) {
  const code = FIRST_CODE + ((value - low) * (LAST_CODE - FIRST_CODE)) / (high - low || 1);
  return Math.min(LAST_CODE, Math.max(FIRST_CODE, code)) / 255;
}

/**
 * The volume's element name, extra attributes and style markup for a view style.
 * @param {string} style a key of VIEW_STYLES
 * @param {object} options iso (the isosurface's value in the variable's units), range (the
 *   variable's), blend (the second variable's BlendedVolumeStyle markup, or '')
 */
export function viewStyleMarkup(style, { iso, range, blend = '' }) {
  const map = (field = '') => `<opacitymapvolumestyle id="style"${field}></opacitymapvolumestyle>`;
  const lit = '<shadedvolumestyle id="shade" lighting="true"></shadedvolumestyle>';
  const composed = (inner) => `<composedvolumestyle id="composed">${inner}</composedvolumestyle>`;
  if (style === 'shaded')
    return { element: 'volumedata', attributes: '', markup: composed(map() + lit + blend) };
  if (style === 'mip')
    return {
      element: 'volumedata',
      attributes: '',
      markup: `<projectionvolumestyle id="projection" type="MAX">${map(' containerField="renderStyle"')}</projectionvolumestyle>`,
    };
  if (style === 'iso') {
    const code = valueToCode(iso ?? (range[0] + range[1]) / 2, range);
    if (!Number.isFinite(code))
      throw new TypeError(`an isosurface needs a finite value, not ${iso}`);
    return {
      element: 'isosurfacevolumedata',
      attributes: ` surfaceValues="${code}"`,
      markup: composed(map() + lit),
    };
  }
  return { element: 'volumedata', attributes: '', markup: blend ? composed(map() + blend) : map() };
}
