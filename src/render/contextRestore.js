// A lost WebGL context (a GPU reset, a driver update, too many contexts) takes every GL object
// with it. x3dom 1.8.3 only logs "recover WebGL state and resources on context lost NYI", so its
// buffers, shaders and textures are rebuilt here: each node's GL state is forgotten, and x3dom
// sets it up again in the next frame as it did for the first one (the scene graph, the DOM and
// the downloaded data are still there).

/** Forgets x3dom's GL objects of a canvas after its context came back; the next frame rebuilds. */
export function forgetX3domGl(x3dom, context, doc) {
  const gl = context.ctx3d;
  context.cache = new x3dom.Cache();
  context.stateManager = new x3dom.StateManager(gl);
  // the per-instance eye index of its WebGL2 draws (for VR), made once per context
  context.eyeIdxBuffer = undefined;
  const scene = doc._scene;
  if (!scene) return;
  const seen = new Set();
  const visit = (node) => {
    if (!node || seen.has(node)) return;
    seen.add(node);
    if (node._webgl !== undefined) node._webgl = undefined;
    if (node._dirty && typeof node._dirty === 'object')
      for (const key of Object.keys(node._dirty)) node._dirty[key] = true;
    for (const child of node._childNodes ?? []) visit(child);
    // geometry, appearance and textures hang off fields, not children, in some nodes
    for (const field of Object.values(node._cf ?? {})) {
      if (field?.node) visit(field.node);
      for (const child of field?.nodes ?? []) visit(child);
    }
  };
  visit(scene);
  scene._webgl = undefined;
  scene._fgnd = undefined;
  const background = scene.getBackground?.();
  if (background) {
    background._webgl = undefined;
    background._dirty = true;
  }
  doc.needRender = true;
}
