// Makes markup written for XHTML work in an HTML page, as the seed paper's Figure 2 is written:
// in text/html a self-closed <ImageTexture … /> is an open tag that swallows its following
// siblings, and the figure also puts an Inline and VolumeData inside an unclosed <Shape>. Before
// x3dom reads the scene, children of leaf elements move back after them, and scene nodes that
// cannot live in a Shape move out of it, which is what the author meant. What valid markup puts
// inside a leaf (a texture's TextureProperties, metadata) stays, so valid pages are left alone.

const LEAVES = new Set([
  'background',
  'viewpoint',
  'orthoviewpoint',
  'navigationinfo',
  'directionallight',
  'pointlight',
  'spotlight',
  'imagetexture',
  'imagetextureatlas',
  'inline',
  'box',
  'sphere',
  'cylinder',
  'cone',
  'material',
  'environment',
]);
const NOT_IN_SHAPE = new Set(['inline', 'volumedata', 'transform', 'group', 'shape', 'switch']);
// what a leaf may hold in valid markup, which stays where it is (x3dom's hand-written volume
// pages give their atlas TextureProperties; moved out, it no longer applies)
const TEXTURES = new Set(['imagetexture', 'imagetextureatlas']);
const belongs = (leaf, child) =>
  child.localName.startsWith('metadata') ||
  (TEXTURES.has(leaf.localName) && child.localName === 'textureproperties');

/** Repairs every <x3d> scene of a document; returns how many elements were moved. */
export function repairPaperMarkup(root) {
  let moved = 0;
  for (const scene of root.querySelectorAll('x3d')) {
    for (const element of [...scene.querySelectorAll('*')]) {
      if (!LEAVES.has(element.localName) || element.children.length === 0) continue;
      let after = element;
      for (const child of [...element.children]) {
        if (belongs(element, child)) continue;
        after.after(child);
        after = child;
        moved++;
      }
    }
    for (const shape of [...scene.querySelectorAll('shape')]) {
      let after = shape;
      for (const child of [...shape.children]) {
        if (!NOT_IN_SHAPE.has(child.localName)) continue;
        after.after(child);
        after = child;
        moved++;
      }
    }
  }
  return moved;
}
