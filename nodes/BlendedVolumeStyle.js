// BlendedVolumeStyle (X3D): a second volume (`voxels`, an ImageTextureAtlas filling the same box,
// slice for slice at the parent's levels) classified by its own `renderStyle` (an opacity map
// by default) and blended with the parent's colour sample by sample:
//   colour = clamp(colour₀ · w₁ + colour₁ · w₂)
// each weight a constant (weightConstant1/2, "CONSTANT") or the opacity of one of the two
// ("ALPHA0", "ALPHA1", "ONE_MINUS_ALPHA0", "ONE_MINUS_ALPHA1"). Colours are premultiplied, so
// w₁ = ONE_MINUS_ALPHA1 and w₂ = CONSTANT 1 put the second volume over the first in every sample.
// Script API: setFrames(urls), the second volume's frames, shown at the parent's frame and blend.
import { defineVolumeStyle, describeChild, textureUrl } from './volumeStyleNode.js';

export const WEIGHT_FUNCTIONS = [
  'CONSTANT',
  'ALPHA0',
  'ALPHA1',
  'ONE_MINUS_ALPHA0',
  'ONE_MINUS_ALPHA1',
  'TABLE',
];

export function defineBlendedVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'blended',
    fields(node, context) {
      node.addField_SFNode('voxels', x3dom.nodeTypes.X3DTextureNode);
      node.addField_SFNode('renderStyle', x3dom.nodeTypes.X3DNode);
      node.addField_SFFloat(context, 'weightConstant1', 0.5);
      node.addField_SFFloat(context, 'weightConstant2', 0.5);
      node.addField_SFString(context, 'weightFunction1', 'CONSTANT');
      node.addField_SFString(context, 'weightFunction2', 'CONSTANT');
      node.addField_SFNode('weightTransferFunction1', x3dom.nodeTypes.X3DTextureNode);
      node.addField_SFNode('weightTransferFunction2', x3dom.nodeTypes.X3DTextureNode);
      node._frames = null;
    },
    describe(node) {
      const atlas = node._cf.voxels.node?.describeAtlas?.() ?? {
        url: textureUrl(node._cf.voxels),
        numberOfSlices: 0,
        slicesOverX: 0,
        slicesOverY: 0,
      };
      return {
        frames: node._frames ?? (atlas.url ? [atlas.url] : []),
        atlas,
        style: describeChild(node._cf.renderStyle),
        weights: [1, 2].map((n) => ({
          constant: Number(node._vf[`weightConstant${n}`]),
          function: String(node._vf[`weightFunction${n}`]).toUpperCase(),
          table: textureUrl(node._cf[`weightTransferFunction${n}`]),
        })),
      };
    },
    methods: {
      /** The second volume's frames (atlas URLs relative to the page, the layout of `voxels`). */
      setFrames(urls) {
        this._frames = urls.map((url) => this._nameSpace.getURL(url));
        this.fieldChanged('voxels');
      },
    },
  });
}
