// OpacityMapVolumeStyle: colour and opacity of each voxel from a transfer function image (N × 1
// RGBA, given as an ImageTexture in containerField transferFunction), scaled by opacityFactor
// and brightened by lightFactor, over the window of codes windowRange (default 0 255). With no
// transfer function: a linear ramp, the voxel value as both grey and opacity (the X3D rule).
// A table set from script (setTransferFunction) replaces the image.
import { defineVolumeStyle, textureUrl } from './volumeStyleNode.js';

export function defineOpacityMapVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'opacityMap',
    fields(node, context) {
      node.addField_SFNode('transferFunction', x3dom.nodeTypes.X3DTextureNode);
      node.addField_SFFloat(context, 'opacityFactor', 1);
      node.addField_SFFloat(context, 'lightFactor', 1);
      node.addField_SFVec2f(context, 'windowRange', 0, 255);
      node._table = null;
      // counts tables set from script, so the renderer uploads each once (and no more)
      node._tableRevision = 0;
    },
    describe(node) {
      return {
        transferFunctionUrl: node._table ? null : textureUrl(node._cf.transferFunction),
        table: node._table,
        opacityFactor: node._vf.opacityFactor,
        lightFactor: node._vf.lightFactor,
        window: [node._vf.windowRange.x, node._vf.windowRange.y],
        revision: node._tableRevision,
      };
    },
    methods: {
      /** Sets the transfer function from 256 RGBA entries (bytes), shown in the next frame. */
      setTransferFunction(table) {
        if (!(table instanceof Uint8Array) || table.length !== 1024)
          throw new TypeError('a transfer function is 256 RGBA bytes (a Uint8Array of 1024)');
        this._table = table;
        this._tableRevision++;
        this.fieldChanged('transferFunction');
      },
      /** Global opacity: scales every entry's opacity (0 hides the volume). */
      setOpacityFactor(factor) {
        if (!(factor >= 0)) throw new RangeError('the opacity factor is a number ≥ 0');
        this._vf.opacityFactor = factor;
        this.fieldChanged('opacityFactor');
      },
      /** Light factor: brightens colours (1 leaves them as the table has them). */
      setLightFactor(factor) {
        if (!(factor >= 0)) throw new RangeError('the light factor is a number ≥ 0');
        this._vf.lightFactor = factor;
        this.fieldChanged('lightFactor');
      },
      /** The window of codes [low, high] stretched over the whole table. */
      setWindow(low, high) {
        if (!(low >= 0 && high <= 255 && high > low))
          throw new RangeError('the window is two codes, 0 ≤ low < high ≤ 255');
        this._vf.windowRange = new x3dom.fields.SFVec2f(low, high);
        this.fieldChanged('windowRange');
      },
    },
  });
}
