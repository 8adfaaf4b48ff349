// The layout of an atlas on the GPU: the one its markup gives, else the one written into its PNG.

/** The atlas layout: the markup's fields, else the layout written into the PNG; or a message. */
export function resolveLayout(given, atlas) {
  const layout =
    given.numberOfSlices > 0 && given.slicesOverX > 0 && given.slicesOverY > 0
      ? given
      : atlas.layout;
  if (!layout)
    return 'the atlas layout is unknown: give numberOfSlices, slicesOverX and slicesOverY (on the ImageTextureAtlas, or on the VolumeData for an ImageTexture)';
  if (layout.slicesOverX * layout.slicesOverY < layout.numberOfSlices) {
    return `${layout.numberOfSlices} slices do not fit in ${layout.slicesOverX} × ${layout.slicesOverY} tiles`;
  }
  if (
    atlas.layout &&
    atlas.layout.width &&
    (atlas.layout.width !== atlas.width || atlas.layout.height !== atlas.height)
  ) {
    return `the image is ${atlas.width}×${atlas.height} but its layout says ${atlas.layout.width}×${atlas.layout.height}`;
  }
  return layout;
}

/** A style's uniforms of an atlas of its own: tilePixels, atlasSlices and atlasSize. */
export function bindAtlasLayout(gl, uniform, atlas, layout) {
  gl.uniform2f(
    uniform('tilePixels'),
    atlas.width / layout.slicesOverX,
    atlas.height / layout.slicesOverY,
  );
  gl.uniform3f(
    uniform('atlasSlices'),
    layout.slicesOverX,
    layout.slicesOverY,
    layout.numberOfSlices,
  );
  // (a uniform a style does not declare is null, and setting it does nothing)
  gl.uniform2f(uniform('atlasSize'), atlas.width, atlas.height);
}
