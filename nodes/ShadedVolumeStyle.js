// ShadedVolumeStyle (X3D): with lighting="true", each sample lit by the scene's lights (x3dom's
// DirectionalLight, PointLight, SpotLight and the headlight) on the gradient of the codes; its
// colour is the diffuse reflectance unless a Material is given. Shadows and the phase function
// (which matters only with scattering) are not drawn; a request for shadows is said.
import { defineVolumeStyle, materialOf } from './volumeStyleNode.js';

export function defineShadedVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'shaded',
    fields: [
      ['SFBool', 'lighting', false],
      ['SFBool', 'shadows', false],
      ['SFString', 'phaseFunction', 'Henyey-Greenstein'],
      ['SFNode', 'material'],
      ['SFNode', 'surfaceNormals'],
    ],
    describe: (node) => ({ material: materialOf(node._cf.material.node) }),
  });
}
