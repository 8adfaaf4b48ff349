// BoundaryEnhancementVolumeStyle (X3D): opacity where the codes change fast (the boundaries
// between air masses), kept (retainedOpacity) where they do not.
import { defineVolumeStyle } from './volumeStyleNode.js';

export function defineBoundaryEnhancementVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'boundaryEnhancement',
    fields: [
      ['SFFloat', 'boundaryOpacity', 0.9],
      ['SFFloat', 'opacityFactor', 2],
      ['SFFloat', 'retainedOpacity', 0.2],
    ],
  });
}
