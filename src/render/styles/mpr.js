// The MPR style's renderer half (x3dom's MPRVolumeStyle): a 'ray' style whose planes are met
// analytically in the shader along the ray as far as it goes (the box, or the building in
// front), the voxel there read through the style's transfer function, its own colour and
// opacity. Its GLSL is shaders/styles/mpr.glsl.
import { bindTable } from './opacityMap.js';

// planes a style may have (uniform array sizes)
export const MAX_PLANES = 4;

export const mprStyle = {
  kind: 'mpr',
  role: 'ray',
  chunk: 'styles/mpr',
  problems(style) {
    return style.planes.length > MAX_PLANES
      ? [
          `an MPRVolumeStyle has ${style.planes.length} planes; Canyon draws the first ${MAX_PLANES}`,
        ]
      : [];
  },
  prepare({ textures }, style) {
    const transferFunction = textures.transferFunction(style);
    if (transferFunction.state !== 'ready') return null;
    return { table: textures.classified(transferFunction, { ...style, unclassified: true }, 1) };
  },
  bind(binder, { table }, style) {
    const { gl, uniform } = binder;
    bindTable(binder, table, [0, 255]);
    const planes = style.planes.slice(0, MAX_PLANES);
    const values = new Float32Array(4 * MAX_PLANES);
    planes.forEach(({ normal, position }, n) => values.set([...normal, position], 4 * n));
    gl.uniform4fv(uniform('planes[0]'), values);
    gl.uniform1i(uniform('planeCount'), planes.length);
    gl.uniform1f(uniform('forceOpaque'), style.forceOpaque ? 1 : 0);
  },
};
