// ComposedVolumeStyle (X3D): its renderStyle styles applied one after the other to each sample,
// each taking the colour the one before it made (an opacity map first classifies, an
// enhancement or a blend then changes that colour). Canyon always applies them in the order
// given, which the standard allows whatever `ordered` says.
import { defineVolumeStyle } from './volumeStyleNode.js';

export function defineComposedVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'composed',
    fields(node, context) {
      node.addField_MFNode('renderStyle', x3dom.nodeTypes.X3DNode);
      node.addField_SFBool(context, 'ordered', false);
    },
    describe(node) {
      return {
        ordered: node._vf.ordered,
        styles: node._cf.renderStyle.nodes.map(
          (child) => child.describeStyle?.() ?? { kind: `<${child.typeName()}>` },
        ),
      };
    },
  });
}
