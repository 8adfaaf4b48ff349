// The opacity-map style's renderer half: its transfer function (a table set from script, an
// image, or the X3D ramp) classified for the style's opacity and light factors and the step
// length, bound with the window that maps codes onto it. Its GLSL is shaders/styles/opacityMap.glsl.
import { codeToTableEntry } from '../../shared/transferFunctions.js';

export const opacityMapStyle = {
  kind: 'opacityMap',
  chunk: 'opacityMapStyle',
  /** What the style needs on the GPU, or null while its transfer function loads. */
  prepare(textures, style, sampleDistance) {
    const transferFunction = textures.transferFunction(style);
    if (transferFunction.state !== 'ready') return null;
    return { table: textures.classified(transferFunction, style, sampleDistance) };
  },
  defines() {
    return {};
  },
  bind({ gl, uniforms, bindTexture }, { table }, style) {
    bindTexture(2, table.texture, uniforms.u_transferFunction);
    // positions in the table's entries, as texture coordinates
    const toEntry = codeToTableEntry(...style.window, table.entries, table.factor);
    const width = table.entries * table.factor;
    gl.uniform4f(
      uniforms.u_toEntry,
      toEntry.scale / width,
      toEntry.offset / width,
      toEntry.min / width,
      toEntry.max / width,
    );
  },
};
