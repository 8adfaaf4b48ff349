// CartoonVolumeStyle (X3D): colour in colorSteps flat bands, from orthogonalColor where a surface
// (the gradient of the codes) is seen edge-on to parallelColor where it faces the eye.
import { defineVolumeStyle } from './volumeStyleNode.js';

export function defineCartoonVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'cartoon',
    fields: [
      ['SFInt32', 'colorSteps', 4],
      ['SFColorRGBA', 'orthogonalColor', 1, 1, 1, 1],
      ['SFColorRGBA', 'parallelColor', 0, 0, 0, 1],
      ['SFNode', 'surfaceNormals'],
    ],
  });
}
