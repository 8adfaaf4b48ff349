// VolumeData: a box of `dimensions` (local units, centred on the origin, slices along local z
// with slice 0 at -z, as X3DOM) filled by its `voxels` atlas and drawn with its `renderStyle`.
// The atlas is an ImageTextureAtlas, or an ImageTexture with the atlas fields given here (the
// seed paper's Figure 2), or, when none are given, the layout the converter wrote into the PNG.
// The node parses and checks its fields and hands the renderer a plain description; it owns no
// GL code. Script API: setFrames(urls), setFrame(index, blend), setSampleDistance(voxels).
// `missing` says how missing voxels are treated: "mask" (the default) or "occluded". `levels`
// places unevenly spaced slices at their heights (src/shared/levels.js). A Zarr store's frame
// (`store.zarr#VARIABLE/T` as the voxels' url) streams in bricks within `gpuBudget` MB.
import { VOLUMES } from '../src/render/volumeNodes.js';

export { VOLUMES };

export function defineVolumeData(x3dom) {
  return defineClass(
    x3dom.nodeTypes.X3DChildNode,
    function VolumeData(context) {
      x3dom.nodeTypes.VolumeData.superClass.call(this, context);
      addVolumeFields(this, context, x3dom);
      this._frames = null;
      this._frame = 0;
      this._blend = 0;
      VOLUMES.add(this);
    },
    {
      nodeChanged() {
        VOLUMES.add(this);
        this._unknown = null;
      },
      parentRemoved() {
        if (this._parentNodes.length === 0) VOLUMES.delete(this);
      },
      fieldChanged() {
        if (this._nameSpace?.doc) this._nameSpace.doc.needRender = true;
      },
      /** Preloadable frames: atlas URLs (relative to the page) sharing this node's layout. */
      setFrames(urls) {
        this._frames = urls.map((url) => this._nameSpace.getURL(url));
        this.setFrame(0, 0);
      },
      /** Shows frame `index`, blended by `blend` (0..1) toward the next one; no shader recompile. */
      setFrame(index, blend = 0) {
        if (!Number.isInteger(index) || index < 0)
          throw new RangeError(`a frame is a whole number ≥ 0, not ${index}`);
        if (!(blend >= 0 && blend <= 1))
          throw new RangeError(`the blend weight is a number from 0 to 1, not ${blend}`);
        this._frame = index;
        this._blend = Math.min(1, Math.max(0, blend));
        this.fieldChanged('frame');
      },
      setSampleDistance(voxels) {
        if (!(voxels > 0))
          throw new RangeError('the sample distance is a positive number of voxels');
        this._vf.sampleDistance = voxels;
        this.fieldChanged('sampleDistance');
      },
      /** The volume as plain data for the renderer. */
      describeVolume() {
        return describeVolume(this);
      },
    },
  );
}

/** A VolumeData's fields, X3D's and Canyon's extensions, with their defaults. */
function addVolumeFields(node, context, x3dom) {
  node.addField_SFVec3f(context, 'dimensions', 1, 1, 1);
  node.addField_SFNode('voxels', x3dom.nodeTypes.X3DTextureNode);
  node.addField_SFNode('renderStyle', x3dom.nodeTypes.X3DNode);
  node.addField_SFBool(context, 'allowViewpointInside', true);
  node.addField_SFFloat(context, 'sampleDistance', 0.5);
  node.addField_SFInt32(context, 'numberOfSlices', 0);
  node.addField_SFInt32(context, 'slicesOverX', 0);
  node.addField_SFInt32(context, 'slicesOverY', 0);
  node.addField_SFBool(context, 'render', true);
  // "mask": missing voxels (code 0) contribute nothing and never bleed; "occluded": the
  // scene's opaque geometry hides them (buildings made from the mask), so they are filled
  // from the air beside them and no mask is applied per sample (faster)
  node.addField_SFString(context, 'missing', 'mask');
  // irregular layers (WRF eta levels, stretched grids): the height of each slice's centre
  // above the box's bottom face, in the box's units; empty for evenly spaced slices
  node.addField_MFFloat(context, 'levels', []);
  // a Canyon extension: each ray starts a varying fraction of a step in, so that a fixed
  // step leaves no wood-grain rings (false: every ray starts the same, as x3dom's do)
  node.addField_SFBool(context, 'jitter', true);
  // a Canyon extension: the GPU memory (MB) a streamed store's bricks may take (the brick
  // pool, shared by its frames); the view draws coarser bricks rather than exceed it
  node.addField_SFFloat(context, 'gpuBudget', 512);
}

/** The volume as plain data for the renderer: its box, its atlas, the frame shown, its style. */
function describeVolume(node) {
  const voxels = node._cf.voxels.node;
  const given = voxels?.describeAtlas?.() ?? {
    url: voxels?._vf.url?.[0] ? voxels._nameSpace.getURL(voxels._vf.url[0]) : null,
    numberOfSlices: node._vf.numberOfSlices,
    slicesOverX: node._vf.slicesOverX,
    slicesOverY: node._vf.slicesOverY,
  };
  const frames = node._frames ?? (given.url ? [given.url] : []);
  const index = Math.min(node._frame, Math.max(0, frames.length - 1));
  // no style: the renderer's default (an opacity map with the X3D ramp); a node that is no
  // render style is named, so the renderer can say it is not drawn
  const styleNode = node._cf.renderStyle.node;
  const style = styleNode
    ? (styleNode.describeStyle?.() ?? { kind: `<${styleNode.typeName()}>` })
    : null;
  const d = node._vf.dimensions;
  return {
    render: node._vf.render,
    boxSize: [d.x, d.y, d.z],
    atlas: {
      numberOfSlices: given.numberOfSlices,
      slicesOverX: given.slicesOverX,
      slicesOverY: given.slicesOverY,
    },
    frame: index,
    url: frames[index] ?? null,
    nextUrl: frames[Math.min(index + 1, frames.length - 1)] ?? null,
    prefetch: frames.slice(index + 2, index + 4),
    blend: node._blend,
    sampleDistance: node._vf.sampleDistance,
    allowViewpointInside: node._vf.allowViewpointInside,
    missing: node._vf.missing,
    levels: Array.from(node._vf.levels ?? []),
    jitter: node._vf.jitter !== false,
    budget: Math.max(1, node._vf.gpuBudget) * 2 ** 20,
    style,
    unknown: (node._unknown ??= unknownChildren(node._xmlNode)),
  };
}

/**
 * Elements inside a VolumeData that x3dom made no node of (an X3D style it does not know, a
 * typo): named so that the renderer says they are not drawn, instead of x3dom's silence.
 */
function unknownChildren(element) {
  const known = globalThis.x3dom?.nodeTypesLC ?? {};
  const names = [];
  for (const child of element?.children ?? []) {
    const name = child.localName.toLowerCase();
    if (!(name in known)) names.push(`<${child.localName}>`);
    // an x3dom <Texture>'s <canvas>, <img> or <video> is its picture, not a node
    if (name !== 'texture') names.push(...unknownChildren(child));
  }
  return names;
}
