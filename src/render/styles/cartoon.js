// The cartoon style's renderer half (X3D CartoonVolumeStyle): its two colours and the number of
// bands (1 to 64). Its GLSL is shaders/styles/cartoon.glsl.
import { gradientProblems } from './gradientStyles.js';

export const cartoonStyle = {
  kind: 'cartoon',
  role: 'sample',
  chunk: 'styles/cartoon',
  problems: (style) => gradientProblems('CartoonVolumeStyle', style),
  prepare() {
    return {};
  },
  bind({ gl, uniform }, prepared, style) {
    gl.uniform3fv(uniform('orthogonal'), style.orthogonalColor.slice(0, 3));
    gl.uniform3fv(uniform('parallel'), style.parallelColor.slice(0, 3));
    gl.uniform1f(uniform('steps'), Math.min(64, Math.max(1, Math.round(style.colorSteps))));
  },
};
