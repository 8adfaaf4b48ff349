// The opacity-map style's renderer half: its transfer function (a table set from script, an
// image, or the X3D ramp) classified for the style's opacity and light factors and the step
// length, bound with the window that maps codes onto it. Its GLSL is shaders/styles/opacityMap.glsl.
// With x3dom's factors in the markup the table holds x3dom's samples, and the shader corrects
// them to each ray's step: x3domSteps is x3dom's steps per unit of texture space (0: Canyon's).
import {
  X3DOM_STEP_LENGTH,
  codeToTableEntry,
  visibleCodeRange,
} from '../../shared/transferFunctions.js';

export const opacityMapStyle = {
  kind: 'opacityMap',
  role: 'sample',
  chunk: 'styles/opacityMap',
  classifies: true,
  /** The X3D default: no transfer function (the ramp), factors 1, every code. */
  defaultStyle: {
    kind: 'opacityMap',
    enabled: true,
    transferFunctionUrl: null,
    table: null,
    opacityFactor: 1,
    lightFactor: 1,
    x3dom: null,
    window: [0, 255],
    revision: 0,
  },
  /** What the style needs on the GPU, or null while its transfer function loads. */
  prepare({ textures, sampleDistance }, style) {
    const transferFunction = textures.transferFunction(style);
    if (transferFunction.state !== 'ready') return null;
    const table = textures.classified(transferFunction, style, sampleDistance);
    // the codes it shows at all, for the ray caster's empty-space skipping (kept per window)
    const key = style.window.join();
    if (table.visibleKey !== key) {
      const toEntry = codeToTableEntry(...style.window, table.entries, table.factor);
      table.visible = visibleCodeRange(table.values, toEntry);
      table.visibleKey = key;
    }
    return { table, visible: table.visible };
  },
  bind(binder, { table }, style) {
    bindTable(binder, table, style.window);
    binder.gl.uniform1f(binder.uniform('x3domSteps'), style.x3dom ? 1 / X3DOM_STEP_LENGTH : 0);
  },
};

/**
 * Binds a classified table (VolumeTextures.classified) as a style's `transferFunction`, and as
 * `toEntry` the window [low, high] of codes stretched over it, in texture coordinates.
 */
export function bindTable({ gl, uniform, texture }, table, [low, high]) {
  texture('transferFunction', table.texture);
  const toEntry = codeToTableEntry(low, high, table.entries, table.factor);
  const width = table.entries * table.factor;
  gl.uniform4f(
    uniform('toEntry'),
    toEntry.scale / width,
    toEntry.offset / width,
    toEntry.min / width,
    toEntry.max / width,
  );
}
