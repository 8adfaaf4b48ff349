// IsoSurfaceVolumeData (X3D): a VolumeData drawn as the surfaces where its voxel values (codes
// normalised to 0..1, as the texture holds them) equal surfaceValues; with one value and a
// contourStepSize, also every step from it within 0..1. Surface n is coloured by renderStyle n
// (the last for the rest; with none, lit white, as a ShadedVolumeStyle with lighting on), only
// where the gradient's length (codes per voxel) exceeds surfaceTolerance. A given `gradients`
// texture is not read: normals come from the codes.

export function defineIsoSurfaceVolumeData(x3dom) {
  // registered before it (nodes/index.js)
  const VolumeData = x3dom.nodeTypes.VolumeData;
  const node = defineClass(
    VolumeData,
    function IsoSurfaceVolumeData(context) {
      node.superClass.call(this, context);
      this.addField_MFNode('renderStyle', x3dom.nodeTypes.X3DNode);
      this.addField_SFNode('gradients', x3dom.nodeTypes.X3DTextureNode);
      this.addField_MFFloat(context, 'surfaceValues', []);
      this.addField_SFFloat(context, 'contourStepSize', 0);
      this.addField_SFFloat(context, 'surfaceTolerance', 0);
    },
    {
      describeVolume() {
        const volume = VolumeData.prototype.describeVolume.call(this);
        return {
          ...volume,
          style: {
            kind: 'isoSurface',
            enabled: true,
            values: Array.from(this._vf.surfaceValues ?? []).map(Number),
            contourStepSize: Number(this._vf.contourStepSize),
            surfaceTolerance: Number(this._vf.surfaceTolerance),
            gradients: Boolean(this._cf.gradients.node),
            styles: this._cf.renderStyle.nodes.map(
              (child) => child.describeStyle?.() ?? { kind: `<${child.typeName()}>` },
            ),
          },
        };
      },
    },
  );
  return node;
}
