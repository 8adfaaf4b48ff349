// SegmentedVolumeData (X3D): a VolumeData whose voxels belong to segments (land use, building
// classes), given by segmentIdentifiers (an ImageTextureAtlas of the same layout whose codes are
// the segment numbers 0…255); segment n is drawn with renderStyle n (the default opacity map
// where it has none) unless segmentEnabled n is false. Script API: setSegmentFrames(urls), the
// identifiers' frames when segments change with time (else one for all frames).
import { describeChild, textureUrl } from './volumeStyleNode.js';

export function defineSegmentedVolumeData(x3dom) {
  // registered before it (nodes/index.js)
  const VolumeData = x3dom.nodeTypes.VolumeData;
  const node = defineClass(
    VolumeData,
    function SegmentedVolumeData(context) {
      node.superClass.call(this, context);
      this.addField_MFNode('renderStyle', x3dom.nodeTypes.X3DNode);
      this.addField_SFNode('segmentIdentifiers', x3dom.nodeTypes.X3DTextureNode);
      this.addField_MFBoolean(context, 'segmentEnabled', []);
      this._segmentFrames = null;
    },
    {
      setSegmentFrames(urls) {
        this._segmentFrames = urls.map((url) => this._nameSpace.getURL(url));
        this.fieldChanged('segmentIdentifiers');
      },
      describeVolume() {
        const volume = VolumeData.prototype.describeVolume.call(this);
        const identifiers = this._cf.segmentIdentifiers;
        const atlas = identifiers.node?.describeAtlas?.() ?? { url: textureUrl(identifiers) };
        return {
          ...volume,
          style: {
            kind: 'segmented',
            enabled: true,
            segments: this._segmentFrames ?? (atlas.url ? [atlas.url] : []),
            atlas: { numberOfSlices: 0, slicesOverX: 0, slicesOverY: 0, ...atlas },
            segmentEnabled: Array.from(this._vf.segmentEnabled ?? []).map(Boolean),
            styles: this._cf.renderStyle.nodes.map(
              (child) => describeChild({ node: child }) ?? { kind: `<${child.typeName()}>` },
            ),
          },
        };
      },
    },
  );
  return node;
}
