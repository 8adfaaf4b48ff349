// ImageTextureAtlas: a volume stored as a 2D image of slices (X3DOM's convention, which Canyon's
// dataset contract keeps). Fields: url, numberOfSlices, slicesOverX, slicesOverY. The tile size
// is the image size over the tile counts, and may be fractional (4096 px over 10 tiles).
export function defineImageTextureAtlas(x3dom) {
  return defineClass(
    x3dom.nodeTypes.X3DTextureNode,
    function ImageTextureAtlas(context) {
      x3dom.nodeTypes.ImageTextureAtlas.superClass.call(this, context);
      this.addField_MFString(context, 'url', []);
      this.addField_SFInt32(context, 'numberOfSlices', 0);
      this.addField_SFInt32(context, 'slicesOverX', 0);
      this.addField_SFInt32(context, 'slicesOverY', 0);
    },
    {
      /** The atlas as plain data: absolute URL and layout (0 = not given). */
      describeAtlas() {
        const url = this._vf.url[0] ? this._nameSpace.getURL(this._vf.url[0]) : null;
        return {
          url,
          numberOfSlices: this._vf.numberOfSlices,
          slicesOverX: this._vf.slicesOverX,
          slicesOverY: this._vf.slicesOverY,
        };
      },
    },
  );
}
