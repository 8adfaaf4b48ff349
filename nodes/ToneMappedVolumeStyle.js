// ToneMappedVolumeStyle (X3D): Gooch shading, each sample from coolColor to warmColor as its
// surface (the gradient of the codes) turns toward the light.
import { defineVolumeStyle } from './volumeStyleNode.js';

export function defineToneMappedVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'toneMapped',
    fields: [
      ['SFColorRGBA', 'coolColor', 0, 0, 1, 0],
      ['SFColorRGBA', 'warmColor', 1, 1, 0, 0],
      ['SFNode', 'surfaceNormals'],
    ],
  });
}
