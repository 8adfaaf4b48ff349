// The silhouette-enhancement style's renderer half (X3D SilhouetteEnhancementVolumeStyle): its
// retained and boundary opacities and sharpness. Its GLSL is shaders/styles/silhouetteEnhancement.glsl.
import { gradientProblems } from './gradientStyles.js';

export const silhouetteEnhancementStyle = {
  kind: 'silhouetteEnhancement',
  role: 'sample',
  chunk: 'styles/silhouetteEnhancement',
  problems: (style) => gradientProblems('SilhouetteEnhancementVolumeStyle', style),
  prepare() {
    return {};
  },
  bind({ gl, uniform }, prepared, style) {
    gl.uniform1f(uniform('retained'), style.silhouetteRetainedOpacity);
    gl.uniform1f(uniform('boundary'), style.silhouetteBoundaryOpacity);
    gl.uniform1f(uniform('sharpness'), style.silhouetteSharpness);
  },
};
