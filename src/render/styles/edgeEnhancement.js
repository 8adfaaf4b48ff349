// The edge-enhancement style's renderer half (X3D EdgeEnhancementVolumeStyle): its edge colour
// and the cosine of its gradient threshold. Its GLSL is shaders/styles/edgeEnhancement.glsl.
import { gradientProblems } from './gradientStyles.js';

export const edgeEnhancementStyle = {
  kind: 'edgeEnhancement',
  role: 'sample',
  chunk: 'styles/edgeEnhancement',
  problems: (style) => gradientProblems('EdgeEnhancementVolumeStyle', style),
  prepare() {
    return {};
  },
  bind({ gl, uniform }, prepared, style) {
    gl.uniform3fv(uniform('edgeColour'), style.edgeColor.slice(0, 3));
    gl.uniform1f(uniform('cosThreshold'), Math.cos(style.gradientThreshold));
  },
};
