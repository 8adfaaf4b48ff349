// The tone-mapped style's renderer half (X3D ToneMappedVolumeStyle, Gooch shading): its cool and
// warm colours. Its GLSL is shaders/styles/toneMapped.glsl.
import { gradientProblems } from './gradientStyles.js';

export const toneMappedStyle = {
  kind: 'toneMapped',
  role: 'sample',
  chunk: 'styles/toneMapped',
  problems: (style) => gradientProblems('ToneMappedVolumeStyle', style),
  prepare() {
    return {};
  },
  bind({ gl, uniform }, prepared, style) {
    gl.uniform3fv(uniform('cool'), style.coolColor.slice(0, 3));
    gl.uniform3fv(uniform('warm'), style.warmColor.slice(0, 3));
  },
};
