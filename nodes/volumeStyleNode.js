// The shared half of every render-style node (X3D's X3DVolumeRenderStyleNode): the `enabled`
// field, a redraw when a field changes, and describeStyle(), which hands the renderer plain data
// ({ kind, enabled, …the style's own }) so that no GL code lives in a node. A style node declares
// only its fields (with the standard's defaults) and what it describes.

// numbers each style node, so that what the renderer keeps for one (a table set from script) is
// never taken for another's
let styles = 0;

/**
 * @param {object} x3dom the x3dom global
 * @param {object} options kind (the renderer's name for the style, src/render/styles); fields
 *   (the style's own, as [type, name, ...default] in x3dom's addField_ terms: each is described
 *   as its plain value, colours and vectors as arrays), or a function(node, context) adding them
 *   itself; describe(node) (more of the description, or all of it); methods (on the prototype)
 */
export function defineVolumeStyle(x3dom, { kind, fields = [], describe = null, methods = {} }) {
  const declared = typeof fields === 'function' ? [] : fields;
  const node = defineClass(
    x3dom.nodeTypes.X3DNode,
    function VolumeStyle(context) {
      node.superClass.call(this, context);
      this.addField_SFBool(context, 'enabled', true);
      this._styleId = ++styles;
      if (typeof fields === 'function') fields(this, context);
      for (const [type, name, ...defaults] of declared) {
        if (type === 'SFNode') this.addField_SFNode(name, x3dom.nodeTypes.X3DNode);
        else this[`addField_${type}`](context, name, ...defaults);
      }
    },
    {
      fieldChanged() {
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /** The style as plain data for the renderer. */
      describeStyle() {
        const own = Object.fromEntries(
          declared.map(([type, name]) => [
            name,
            type === 'SFNode' ? Boolean(this._cf[name].node) : plain(this._vf[name]),
          ]),
        );
        return {
          kind,
          id: this._styleId,
          enabled: this._vf.enabled !== false,
          ...own,
          ...(describe?.(this) ?? {}),
        };
      },
      ...methods,
    },
  );
  return node;
}

/** A field's value as plain data: colours and vectors as arrays, numbers and text as they are. */
function plain(value) {
  if (value === null || typeof value !== 'object') return value;
  if ('a' in value) return [value.r, value.g, value.b, value.a];
  if ('r' in value) return [value.r, value.g, value.b];
  if ('z' in value) return [value.x, value.y, value.z];
  if ('x' in value) return [value.x, value.y];
  return value;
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

/** An X3D Material node as the shading styles use it, or null. */
export function materialOf(material) {
  if (!material?._vf?.diffuseColor) return null;
  const rgb = (colour) => [colour.r, colour.g, colour.b];
  return {
    diffuseColor: rgb(material._vf.diffuseColor),
    specularColor: rgb(material._vf.specularColor),
    emissiveColor: rgb(material._vf.emissiveColor),
    ambientIntensity: material._vf.ambientIntensity,
    shininess: material._vf.shininess,
  };
}
