// ProjectionVolumeStyle (X3D Volume Rendering component): each ray shows the maximum (type
// "MAX", the default), minimum ("MIN") or average ("AVERAGE") intensity of the voxels it crosses,
// in grey, among the buildings as every Canyon style is; with MAX and intensityThreshold > 0
// (0..1 of the code range), the first local maximum above the threshold (LMIP). Fields and
// defaults as the standard has them; an unknown type is reported and drawn as MAX. A Canyon
// extension: an OpacityMapVolumeStyle inside it (containerField "renderStyle") colours the
// projected value through its transfer function instead of grey (clear where the function is).
import { defineVolumeStyle, describeChild } from './volumeStyleNode.js';

const TYPES = ['MAX', 'MIN', 'AVERAGE'];

export function defineProjectionVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'projection',
    fields(node, context) {
      node.addField_SFString(context, 'type', 'MAX');
      node.addField_SFFloat(context, 'intensityThreshold', 0);
      node.addField_SFNode('renderStyle', x3dom.nodeTypes.X3DNode);
    },
    describe(node) {
      const given = String(node._vf.type).toUpperCase();
      if (!TYPES.includes(given) && node._reported !== given) {
        node._reported = given;
        console.error(
          `Canyon: ProjectionVolumeStyle type="${node._vf.type}" is not one of ${TYPES.join(', ')}; drawn as MAX`,
        );
      }
      const threshold = Math.min(1, Math.max(0, Number(node._vf.intensityThreshold) || 0));
      return {
        type: TYPES.includes(given) ? given : 'MAX',
        intensityThreshold: threshold,
        style: describeChild(node._cf.renderStyle),
      };
    },
  });
}
