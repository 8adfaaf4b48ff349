// OpacityMapVolumeStyle: colour and opacity of each voxel from a transfer function image (N × 1
// RGBA, any X3D texture in containerField transferFunction: an ImageTexture, a PixelTexture,
// x3dom's <Texture> with a script-filled <canvas> or an <img>) over the window of codes
// windowRange (default 0 255). With no transfer function: a linear ramp, the voxel value as both
// grey and opacity (the X3D rule). A table set from script (setTransferFunction) replaces the
// image.
// Two pairs of factors, kept apart. The markup's opacityFactor and lightFactor (x3dom's fields;
// X3D has none) mean what x3dom 1.8.3 makes of them, so that its pages look as it draws them:
// opacity a · opacityFactor per 1/85 of its ray, colour · lightFactor (src/shared/
// transferFunctions.js); given neither, the table is drawn as it is (x3dom would take 6 and 1.2).
// The script API's setOpacityFactor and setLightFactor keep Canyon's meaning (the viewer's global
// opacity and light): a scale of each voxel's opacity and of its colour.
import { defineVolumeStyle, transferFunctionOf } from './volumeStyleNode.js';

// x3dom 1.8.3's defaults, for a factor the markup leaves out when it gives the other
const X3DOM_DEFAULTS = { opacityFactor: 6, lightFactor: 1.2 };

export function defineOpacityMapVolumeStyle(x3dom) {
  return defineVolumeStyle(x3dom, {
    kind: 'opacityMap',
    fields(node, context) {
      node.addField_SFNode('transferFunction', x3dom.nodeTypes.X3DTextureNode);
      // whether the markup gives x3dom's factors (asked before x3dom writes its defaults back
      // into the element as attributes)
      node._x3domFactors = Object.keys(X3DOM_DEFAULTS).some((name) =>
        context?.xmlNode?.hasAttribute?.(name),
      );
      node.addField_SFFloat(context, 'opacityFactor', X3DOM_DEFAULTS.opacityFactor);
      node.addField_SFFloat(context, 'lightFactor', X3DOM_DEFAULTS.lightFactor);
      // Canyon's factors, set from script only
      node._opacity = 1;
      node._light = 1;
      node.addField_SFVec2f(context, 'windowRange', 0, 255);
      node._table = null;
      // counts tables set from script, so the renderer uploads each once (and no more)
      node._tableRevision = 0;
    },
    describe(node) {
      return {
        ...transferFunctionOf(node._table ? null : node._cf.transferFunction),
        table: node._table,
        opacityFactor: node._opacity,
        lightFactor: node._light,
        x3dom: node._x3domFactors
          ? { opacityFactor: node._vf.opacityFactor, lightFactor: node._vf.lightFactor }
          : null,
        window: [node._vf.windowRange.x, node._vf.windowRange.y],
        revision: node._tableRevision,
      };
    },
    methods: {
      fieldChanged(name) {
        // an attribute set later is markup too; x3dom's writing back its defaults is not
        if (/^(opacity|light)factor$/i.test(name))
          this._x3domFactors ||= Object.entries(X3DOM_DEFAULTS).some(
            ([field, value]) => this._vf[field] !== value,
          );
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /** Sets the transfer function from 256 RGBA entries (bytes), shown in the next frame. */
      setTransferFunction(table) {
        if (!(table instanceof Uint8Array) || table.length !== 1024)
          throw new TypeError('a transfer function is 256 RGBA bytes (a Uint8Array of 1024)');
        this._table = table;
        this._tableRevision++;
        this.fieldChanged('transferFunction');
      },
      /**
       * Global opacity (Canyon's meaning, not the markup field's): scales every entry's opacity
       * per voxel (0 hides the volume), before any x3dom factors of the markup.
       */
      setOpacityFactor(factor) {
        if (!(factor >= 0)) throw new RangeError('the opacity factor is a number ≥ 0');
        this._opacity = factor;
        this.fieldChanged('canyonOpacity');
      },
      /** Light factor (Canyon's meaning): brightens colours, clamped (1 leaves them as they are). */
      setLightFactor(factor) {
        if (!(factor >= 0)) throw new RangeError('the light factor is a number ≥ 0');
        this._light = factor;
        this.fieldChanged('canyonLight');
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
