// PixelTexture3D (X3D Texturing3D) as a VolumeData's (or a BlendedVolumeStyle's) voxels: its
// `image` (MFInt32, as the standard: components, width, height, depth, then one value a voxel,
// x fastest, each packed as an SFImage pixel: 0xII, 0xIIAA, 0xRRGGBB or 0xRRGGBBAA). A voxel's
// code is its intensity (its red, with 3 or 4 components), as an atlas's; code 0 or alpha 0 is
// missing. Handed to the renderer as an NRRD in memory (a blob URL), read as ImageTexture3D's
// files are. Replaces x3dom's node of that name, which has no image field.
import { writeNrrd } from '../src/shared/nrrd.js';

export function definePixelTexture3D(x3dom) {
  return defineClass(
    x3dom.nodeTypes.X3DTexture3DNode ?? x3dom.nodeTypes.X3DTextureNode,
    function PixelTexture3D(context) {
      x3dom.nodeTypes.PixelTexture3D.superClass.call(this, context);
      this.addField_MFInt32(context, 'image', [0, 0, 0, 0]);
      this.addField_SFBool(context, 'repeatS', false);
      this.addField_SFBool(context, 'repeatT', false);
      this.addField_SFBool(context, 'repeatR', false);
      this.addField_SFNode('textureProperties', x3dom.nodeTypes.X3DNode);
      this._blob = null;
    },
    {
      fieldChanged(name) {
        if (name === 'image') this._changed = true;
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /**
       * The volume as the atlas path takes it: a blob URL of its NRRD, made again only when the
       * image's values change (x3dom also reports the field when it writes its value back).
       */
      describeAtlas() {
        if (!this._blob || this._changed) {
          this._changed = false;
          const image = Array.from(this._vf.image ?? []);
          const key = image.join(' ');
          if (this._blob?.key !== key) {
            // the earlier volume may still be loading from its URL: it is left to the page's end
            const file = pixelNrrd(image, this._DEF);
            this._blob = { key, url: URL.createObjectURL(new Blob([file])) };
          }
        }
        return { url: this._blob.url, numberOfSlices: 0, slicesOverX: 0, slicesOverY: 0 };
      },
    },
  );
}

/** The image as an NRRD of codes (NaN where missing); one of a wrong size is refused as it loads. */
function pixelNrrd(image, name) {
  const [components, width, height, depth] = image;
  const count = width * height * depth;
  const content = `the PixelTexture3D${name ? ` DEF="${name}"` : ''}'s image (${components} components, ${width}×${height}×${depth}: ${count} values after the first four, ${Math.max(0, image.length - 4)} given)`;
  if (!(components >= 1 && components <= 4) || !(count > 0) || image.length - 4 !== count) {
    const sizes = [width, height, depth].map((n) => (n > 0 ? n : 1));
    return writeNrrd(image.slice(4), sizes, { content });
  }
  const values = new Float32Array(count);
  for (let n = 0; n < count; n++) {
    const pixel = image[4 + n] >>> 0;
    const code =
      components >= 3
        ? (pixel >>> (components === 4 ? 24 : 16)) & 255
        : (pixel >>> (components === 2 ? 8 : 0)) & 255;
    const alpha = components === 2 || components === 4 ? pixel & 255 : 255;
    values[n] = code === 0 || alpha === 0 ? NaN : code;
  }
  return writeNrrd(values, [width, height, depth], { content, min: 1, max: 255 });
}
