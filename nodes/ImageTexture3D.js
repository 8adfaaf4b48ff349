// ImageTexture3D (X3D Texturing3D) as a VolumeData's (or a BlendedVolumeStyle's) voxels: the
// volume in the file at `url`, an NRRD (src/shared/nrrd.js; raw, gzip or ascii, integer or float
// values made codes 1..255 over their range). Replaces x3dom's node of that name, which fetched
// the file as an image. Fields as the standard: url, repeatS, repeatT, repeatR (FALSE; a volume
// is never repeated), textureProperties.
export function defineImageTexture3D(x3dom) {
  return defineClass(
    x3dom.nodeTypes.X3DTexture3DNode ?? x3dom.nodeTypes.X3DTextureNode,
    function ImageTexture3D(context) {
      x3dom.nodeTypes.ImageTexture3D.superClass.call(this, context);
      this.addField_MFString(context, 'url', []);
      this.addField_SFBool(context, 'repeatS', false);
      this.addField_SFBool(context, 'repeatT', false);
      this.addField_SFBool(context, 'repeatR', false);
      this.addField_SFNode('textureProperties', x3dom.nodeTypes.X3DNode);
    },
    {
      /** The volume as the atlas path takes it: its URL; the layout comes with the file. */
      describeAtlas() {
        const url = this._vf.url[0] ? this._nameSpace.getURL(this._vf.url[0]) : null;
        return { url, numberOfSlices: 0, slicesOverX: 0, slicesOverY: 0 };
      },
    },
  );
}
