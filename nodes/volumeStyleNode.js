// The shared half of every render-style node (X3D's X3DVolumeRenderStyleNode): the `enabled`
// field, a redraw when a field changes, and describeStyle(), which hands the renderer plain data
// ({ kind, enabled, …the style's own }) so that no GL code lives in a node. A style node declares
// only its fields (with the standard's defaults) and what it describes.

/**
 * @param {object} x3dom the x3dom global
 * @param {object} options kind (the renderer's name for the style, src/render/styles), fields
 *   (called with the node and x3dom's context in the constructor: add the style's fields),
 *   describe(node) (the style's own part of the description), methods (more on the prototype)
 */
// numbers each style node, so that what the renderer keeps for one (a table set from script) is
// never taken for another's
let styles = 0;

export function defineVolumeStyle(x3dom, { kind, fields, describe, methods = {} }) {
  const node = defineClass(
    x3dom.nodeTypes.X3DNode,
    function VolumeStyle(context) {
      node.superClass.call(this, context);
      this.addField_SFBool(context, 'enabled', true);
      this._styleId = ++styles;
      fields(this, context);
    },
    {
      fieldChanged() {
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /** The style as plain data for the renderer. */
      describeStyle() {
        return { kind, id: this._styleId, enabled: this._vf.enabled !== false, ...describe(this) };
      },
      ...methods,
    },
  );
  return node;
}

/** The description of the style node in a node field, or null (none, or not a render style). */
export function describeChild(field) {
  return field?.node?.describeStyle?.() ?? null;
}

/** An absolute URL of a texture node in a field (its first url), or null. */
export function textureUrl(field) {
  const texture = field?.node;
  return texture?._vf.url?.[0] ? texture._nameSpace.getURL(texture._vf.url[0]) : null;
}
