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

/**
 * What a texture node in a field holds, as plain data, for a transfer function: null (none);
 * { url } (an ImageTexture, or x3dom's <Texture> with a url or an <img> child); { pixels, width,
 * revision } (the first row as RGBA bytes, and a hash of them that changes with its content) from
 * a PixelTexture's image or the <canvas> inside an x3dom <Texture>, read again each time (a
 * script may redraw it; x3dom 1.8.3 reads it once); or { error } naming what cannot be read.
 */
export function describeTexture(field) {
  const texture = field?.node;
  if (!texture) return null;
  const name = `<${texture.typeName()}${texture._DEF ? ` DEF="${texture._DEF}"` : ''}>`;
  const url = textureUrl(field);
  if (url) return { url };
  if (texture._vf.image?.width > 0) return imagePixels(texture._vf.image);
  if (texture._canvas) return canvasPixels(texture._canvas, name);
  return {
    error: `the transfer function ${name} holds nothing Canyon can read (give it a url, an image, or a <canvas> or <img> inside an x3dom <Texture>); the ramp is drawn instead`,
  };
}

/** A style's transfer function as the renderer takes it (src/render/volumeTextures.js). */
export function transferFunctionOf(field) {
  const texture = describeTexture(field);
  return {
    transferFunctionUrl: texture?.url ?? null,
    transferFunctionPixels: texture?.pixels ? texture : null,
    transferFunctionError: texture?.error ?? null,
  };
}

/** An SFImage's first row (X3D's bottom row) as RGBA: 1 component grey and opacity, 2 grey and alpha. */
function imagePixels({ width, comp, array }) {
  const pixels = new Uint8Array(width * 4);
  for (let x = 0; x < width; x++) {
    const value = (c) => array[x * comp + c] ?? 0;
    const rgba =
      comp === 1
        ? [value(0), value(0), value(0), value(0)]
        : comp === 2
          ? [value(0), value(0), value(0), value(1)]
          : [value(0), value(1), value(2), comp === 4 ? value(3) : 255];
    pixels.set(rgba, 4 * x);
  }
  return { pixels, width, revision: hash(pixels) };
}

/** A canvas's first row (drawn into a 2D canvas, so that a WebGL one reads too). */
function canvasPixels(canvas, name) {
  if (!(canvas.width > 0 && canvas.height > 0))
    return { error: `the transfer function ${name}'s <canvas> is empty (0 pixels wide or high)` };
  const copy = (canvasPixels.copy ??= document.createElement('canvas'));
  copy.width = canvas.width;
  copy.height = 1;
  const context = copy.getContext('2d', { willReadFrequently: true });
  context.clearRect(0, 0, copy.width, 1);
  context.drawImage(canvas, 0, 0);
  try {
    const pixels = new Uint8Array(context.getImageData(0, 0, copy.width, 1).data.buffer);
    return { pixels, width: copy.width, revision: hash(pixels) };
  } catch (error) {
    return {
      error: `the transfer function ${name}'s <canvas> cannot be read (${error.message}): draw only same-origin or CORS images into it`,
    };
  }
}

/** A 32-bit FNV-1a hash of bytes. */
function hash(bytes) {
  let h = 0x811c9dc5;
  for (const byte of bytes) h = Math.imul(h ^ byte, 0x01000193);
  return (h >>> 0).toString(36);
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
