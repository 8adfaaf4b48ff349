// SilhouetteEnhancementVolumeStyle (X3D): opacity where a surface (the gradient of the codes) is
// seen edge-on, so outlines stand out of smooth fields.
import { defineVolumeStyle } from './volumeStyleNode.js';

export function defineSilhouetteEnhancementVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'silhouetteEnhancement',
    fields: [
      ['SFFloat', 'silhouetteBoundaryOpacity', 0],
      ['SFFloat', 'silhouetteRetainedOpacity', 1],
      ['SFFloat', 'silhouetteSharpness', 0.5],
      ['SFNode', 'surfaceNormals'],
    ],
  });
}
