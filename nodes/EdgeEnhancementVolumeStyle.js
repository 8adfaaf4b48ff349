// EdgeEnhancementVolumeStyle (X3D): samples whose surface (the gradient of the codes) turns away
// from the eye by more than gradientThreshold radians are darkened toward edgeColor.
import { defineVolumeStyle } from './volumeStyleNode.js';

export function defineEdgeEnhancementVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'edgeEnhancement',
    fields: [
      ['SFColorRGBA', 'edgeColor', 0, 0, 0, 1],
      ['SFFloat', 'gradientThreshold', 0.4],
      ['SFNode', 'surfaceNormals'],
    ],
  });
}
