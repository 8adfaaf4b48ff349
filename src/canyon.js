// Canyon for any page: load x3dom.js, then this; <VolumeData>, <ImageTextureAtlas>,
// <OpacityMapVolumeStyle> and <StreamLineFlowStyle> markup then renders as hybrid volumes and
// wind streamlines (npm run build bundles both into dist/canyon.js).
import { registerCanyonNodes } from '../nodes/index.js';
import { installHybridRenderer } from './render/HybridRenderer.js';
import { repairPaperMarkup } from './compat/paperMarkup.js';
import { installTextLog } from './compat/x3domLog.js';

const x3dom = globalThis.x3dom;
if (!x3dom) throw new Error('Canyon: load x3dom.js before canyon.js');
installTextLog(x3dom);
registerCanyonNodes(x3dom);
installHybridRenderer(x3dom);
// x3dom reads the scene at window load; the markup is whole from DOMContentLoaded on
if (document.readyState === 'loading')
  document.addEventListener('DOMContentLoaded', () => repairPaperMarkup(document));
else repairPaperMarkup(document);
