// MPRVolumeStyle (x3dom's extension; d3-x3d's VolumeSliceChart draws with it): multiplanar
// reconstruction, each ray showing the voxel where it first meets one of the style's `planes`
// (MPRPlane nodes) inside the box, through its `transferFunction` (any X3D texture, as the
// opacity map's; the grey ramp without one), opaque when `forceOpaque` (the default, x3dom's).
// Where the ray meets a building first, or a missing voxel, it shows nothing of the volume.
import { defineVolumeStyle, transferFunctionOf } from './volumeStyleNode.js';

export function defineMPRVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'mpr',
    fields(node, context) {
      node.addField_SFNode('transferFunction', x3dom.nodeTypes.X3DTextureNode);
      node.addField_SFBool(context, 'forceOpaque', true);
      node.addField_MFNode('planes', x3dom.nodeTypes.MPRPlane);
    },
    describe(node) {
      return {
        ...transferFunctionOf(node._cf.transferFunction),
        table: null,
        revision: 0,
        forceOpaque: node._vf.forceOpaque !== false,
        planes: node._cf.planes.nodes
          .map((plane) => plane.describePlane?.())
          .filter((plane) => plane?.enabled),
      };
    },
  });
}
