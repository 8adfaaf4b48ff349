// Registers Canyon's X3DOM nodes on the x3dom core build (which has no VolumeRendering
// component, so nothing collides; ImageTextureAtlas replaces the core's texture of that name).
// Base types first, then the nodes that refer to them.
import { defineImageTextureAtlas } from './ImageTextureAtlas.js';
import { defineImageTexture3D } from './ImageTexture3D.js';
import { definePixelTexture3D } from './PixelTexture3D.js';
import { defineOpacityMapVolumeStyle } from './OpacityMapVolumeStyle.js';
import { defineVolumeData } from './VolumeData.js';
import { defineIsoSurfaceVolumeData } from './IsoSurfaceVolumeData.js';
import { defineSegmentedVolumeData } from './SegmentedVolumeData.js';
import { defineStreamLineFlowStyle } from './StreamLineFlowStyle.js';
import { defineProjectionVolumeStyle } from './ProjectionVolumeStyle.js';
import { defineComposedVolumeStyle } from './ComposedVolumeStyle.js';
import { defineBlendedVolumeStyle } from './BlendedVolumeStyle.js';
import { defineShadedVolumeStyle } from './ShadedVolumeStyle.js';
import { defineToneMappedVolumeStyle } from './ToneMappedVolumeStyle.js';
import { defineEdgeEnhancementVolumeStyle } from './EdgeEnhancementVolumeStyle.js';
import { defineSilhouetteEnhancementVolumeStyle } from './SilhouetteEnhancementVolumeStyle.js';
import { defineBoundaryEnhancementVolumeStyle } from './BoundaryEnhancementVolumeStyle.js';
import { defineCartoonVolumeStyle } from './CartoonVolumeStyle.js';
import { defineMPRPlane } from './MPRPlane.js';
import { defineMPRVolumeStyle } from './MPRVolumeStyle.js';

export { VOLUMES } from './VolumeData.js';

export function registerCanyonNodes(x3dom) {
  x3dom.registerNodeType('ImageTextureAtlas', 'Texturing', defineImageTextureAtlas(x3dom));
  // volumes as voxels, replacing x3dom's nodes of these names (an image fetch, no image field)
  x3dom.registerNodeType('ImageTexture3D', 'Texturing3D', defineImageTexture3D(x3dom));
  x3dom.registerNodeType('PixelTexture3D', 'Texturing3D', definePixelTexture3D(x3dom));
  x3dom.registerNodeType(
    'OpacityMapVolumeStyle',
    'VolumeRendering',
    defineOpacityMapVolumeStyle(x3dom),
  );
  x3dom.registerNodeType(
    'ProjectionVolumeStyle',
    'VolumeRendering',
    defineProjectionVolumeStyle(x3dom),
  );
  x3dom.registerNodeType(
    'ComposedVolumeStyle',
    'VolumeRendering',
    defineComposedVolumeStyle(x3dom),
  );
  x3dom.registerNodeType('BlendedVolumeStyle', 'VolumeRendering', defineBlendedVolumeStyle(x3dom));
  for (const [name, define] of Object.entries({
    ShadedVolumeStyle: defineShadedVolumeStyle,
    ToneMappedVolumeStyle: defineToneMappedVolumeStyle,
    EdgeEnhancementVolumeStyle: defineEdgeEnhancementVolumeStyle,
    SilhouetteEnhancementVolumeStyle: defineSilhouetteEnhancementVolumeStyle,
    BoundaryEnhancementVolumeStyle: defineBoundaryEnhancementVolumeStyle,
    CartoonVolumeStyle: defineCartoonVolumeStyle,
    // x3dom's extension: a plane before the style that holds it
    MPRPlane: defineMPRPlane,
    MPRVolumeStyle: defineMPRVolumeStyle,
  }))
    x3dom.registerNodeType(name, 'VolumeRendering', define(x3dom));
  x3dom.registerNodeType(
    'StreamLineFlowStyle',
    'VolumeRendering',
    defineStreamLineFlowStyle(x3dom),
  );
  x3dom.registerNodeType('VolumeData', 'VolumeRendering', defineVolumeData(x3dom));
  x3dom.registerNodeType(
    'IsoSurfaceVolumeData',
    'VolumeRendering',
    defineIsoSurfaceVolumeData(x3dom),
  );
  x3dom.registerNodeType(
    'SegmentedVolumeData',
    'VolumeRendering',
    defineSegmentedVolumeData(x3dom),
  );
}
