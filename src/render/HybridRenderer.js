// The hybrid renderer: x3dom draws the opaque scene (buildings, lines) as usual, but into a
// framebuffer of ours with a depth texture (so it works on WebGL2, where x3dom's own depth maps
// silently return colour); then each VolumeData is ray-cast over it, each ray ending at the scene
// depth; then both are put on the canvas. Wind volumes (StreamLineFlowStyle) become line geometry
// in x3dom's own pass (streamlineLayer.js). Nodes describe what to draw; this file owns the GL.
import { debugSwitch } from '../shared/debugSwitches.js';
import { recordDraw } from './drawStats.js';
import { SHADERS, CHUNKS } from './shaders.js';
import { assembleShader, compileProgram, definesKey } from './shaderSource.js';
import { VolumeTextures } from './volumeTextures.js';
import { forgetX3domGl } from './contextRestore.js';
import { StreamlineLayer } from './streamlineLayer.js';
import { VOLUMES } from './volumeNodes.js';
import { styleProgram, prepareStyles, bindStyles } from './styles/styleProgram.js';
import { resolveLayout } from './atlasLayout.js';
import { sceneLights } from './sceneLights.js';
import { prepareSource } from './sources/index.js';
import { overlayBox } from './sceneOverlay.js';

const STEP_LIMITS = [256, 1024, 4096, 16384];
// the texture unit of the empty-space blocks (the styles' units are 2 and 7 to 14)
const BLOCK_UNIT = 15;

/** Hooks every x3dom canvas created from now on (call before x3dom initialises). */
export function installHybridRenderer(x3dom) {
  const setupContext = x3dom.gfx_webgl;
  x3dom.gfx_webgl = function canyonContext(canvas, x3dElem) {
    const context = setupContext(canvas, x3dElem);
    if (!context)
      showError(
        x3dElem,
        'WebGL is not available in this browser (or is switched off), so the scene cannot be drawn',
      );
    if (context) {
      try {
        context.canyon = new HybridRenderer(x3dom, context, x3dElem);
      } catch (error) {
        showError(x3dElem, `Canyon cannot render volumes here: ${error.message}`);
      }
    }
    return context;
  };
}

/**
 * A readable message over the scene (and in the console, once); the rest keeps rendering. A
 * message with a `key` replaces the earlier one of that key (a count that grows).
 */
export function showError(x3dElem, message, key = null) {
  if (!x3dElem || typeof document === 'undefined') {
    console.error(`Canyon: ${message}`);
    return;
  }
  const box = overlayBox(x3dElem, 'canyon-errors', { role: 'alert' }, 'left:8px;top:8px;right:8px');
  if ([...box.children].some((line) => line.textContent === message)) return;
  const earlier = key && [...box.children].find((line) => line.dataset.key === key);
  if (earlier) {
    earlier.textContent = message;
    return;
  }
  console.error(`Canyon: ${message}`);
  const line = document.createElement('div');
  if (key) line.dataset.key = key;
  line.textContent = message;
  line.style.cssText =
    'background:rgba(140,20,20,.85);padding:4px 8px;margin-bottom:4px;border-radius:3px';
  box.appendChild(line);
}

/**
 * Whether x3dom would draw a node: it and every ancestor have render on, and a Switch above it
 * has chosen its branch.
 */
export function isRendered(node) {
  for (let child = null, at = node; at; child = at, at = at._parentNodes?.[0]) {
    if (at._vf?.render === false) return false;
    if (child && at.typeName?.() === 'Switch') {
      const chosen = at._cf?.children?.nodes?.[at._vf.whichChoice];
      if (chosen !== child) return false;
    }
  }
  return true;
}

export class HybridRenderer {
  constructor(x3dom, context, x3dElem) {
    const gl = context.ctx3d;
    this.x3dom = x3dom;
    this.context = context;
    this.x3dElem = x3dElem;
    this.gl = gl;
    this.webgl2 =
      typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext;
    this.programs = new Map();
    this.targets = null;
    // the 3D texture path is the fast one; ?canyon-atlas-2d in the page's address forces the 2D
    // atlas path (for comparisons and tests)
    this.useTexture3D = !debugSwitch('canyon-atlas-2d');
    // ?canyon-no-skip samples every step, empty blocks too (for comparisons and tests)
    this.skipEmpty = !debugSwitch('canyon-no-skip');
    this.redirect = false;
    this.frames = 0;
    this.streamlines = new StreamlineLayer((message) => showError(x3dElem, message));
    this.lost = false;
    this.restored = 0;
    this.textures = this.webgl2 ? new VolumeTextures(gl, this.texturesChanged()) : null;
    // x3dom binds the default framebuffer (null) for its main pass; send it to ours instead
    const bind = gl.bindFramebuffer.bind(gl);
    this.bindFramebuffer = bind;
    gl.bindFramebuffer = (target, framebuffer) =>
      bind(
        target,
        framebuffer === null && this.redirect ? this.targets.sceneFramebuffer : framebuffer,
      );
    this.hookRenderScene(context);
    this.watchContext(context);
  }

  /**
   * What the textures' changes do: a frame that cannot be drawn is said over the scene (failed
   * frames in one line, however many: "3 frames cannot be drawn; the first: …"), and every
   * volume's scene is drawn again.
   */
  texturesChanged() {
    const failed = new Set();
    const x3dElem = this.x3dElem;
    return (entry) => {
      if (entry.state === 'error' && entry.kind === 'atlas' && !failed.has(entry.url)) {
        failed.add(entry.url);
        const count = failed.size === 1 ? '1 frame' : `${failed.size} frames`;
        showError(x3dElem, `${count} cannot be drawn; the first: ${entry.error}`, 'frames');
      } else if (entry.state === 'error' && entry.kind !== 'atlas') showError(x3dElem, entry.error);
      for (const volume of VOLUMES)
        if (volume._nameSpace?.doc) volume._nameSpace.doc.needRender = true;
    };
  }

  /**
   * x3dom's renderScene, ours: wind volumes become line geometry in x3dom's own pass, which is
   * drawn into our framebuffer; then the other volumes are ray-cast over it.
   */
  hookRenderScene(context) {
    const gl = this.gl;
    const x3dElem = this.x3dElem;
    const renderScene = context.renderScene.bind(context);
    context.renderScene = (viewarea, vrFrameData) => {
      if (this.lost || gl.isContextLost()) return;
      const shown = [...VOLUMES].filter(
        (volume) => volume._nameSpace?.doc === viewarea._doc && isRendered(volume),
      );
      // wind volumes (StreamLineFlowStyle) are drawn as line geometry in x3dom's own pass; the
      // others are ray-cast over it
      const lines = new Set();
      const volumes = [];
      for (const volume of shown) {
        const description = volume.describeVolume();
        if (description.style?.kind === 'streamlines') {
          lines.add(volume);
          this.streamlines.update(volume, description);
        } else volumes.push({ volume, description });
      }
      this.streamlines.retain(lines);
      if (volumes.length === 0 || vrFrameData) {
        renderScene(viewarea, vrFrameData);
        return;
      }
      if (!this.webgl2) {
        renderScene(viewarea, vrFrameData);
        showError(x3dElem, 'volumes need WebGL 2, which this browser does not offer here');
        return;
      }
      this.ensureTargets(context.canvas.width, context.canvas.height);
      this.redirect = true;
      try {
        renderScene(viewarea, vrFrameData);
      } finally {
        this.redirect = false;
      }
      this.drawVolumes(viewarea, volumes);
      this.frames++;
    };
  }

  /**
   * A lost context: nothing is drawn until it comes back; then every GL object (ours and
   * x3dom's) is made again and the scene redrawn.
   */
  watchContext(context) {
    const gl = this.gl;
    const x3dom = this.x3dom;
    gl.canvas.addEventListener?.('webglcontextlost', () => {
      this.lost = true;
    });
    gl.canvas.addEventListener?.('webglcontextrestored', () => {
      this.lost = false;
      this.programs.clear();
      this.targets = null;
      this.box = null;
      this.emptyArray = null;
      this.textures = new VolumeTextures(gl, this.textures.onChange);
      this.restored++;
      const canvas = x3dom.canvases.find((candidate) => candidate.gl === context);
      if (canvas?.doc) forgetX3domGl(x3dom, context, canvas.doc);
    });
  }

  /**
   * A program, built once per shader, defines and own chunks (the volume's `<style>` and
   * `<source>` includes).
   */
  program(name, defines, vertexName = 'fullscreenVertex', own = {}) {
    const key = `${name}|${vertexName}|${definesKey(defines)}|${own.source}|${own.style}`;
    if (!this.programs.has(key)) {
      // a program that fails to build is remembered as failed, not rebuilt every frame
      try {
        const fragment = assembleShader(SHADERS[name], { ...CHUNKS, ...own }, defines);
        const vertex = assembleShader(SHADERS[vertexName], CHUNKS);
        this.programs.set(key, compileProgram(this.gl, vertex, fragment));
      } catch (error) {
        this.programs.set(key, error);
      }
    }
    const program = this.programs.get(key);
    if (program instanceof Error) throw program;
    return program;
  }

  ensureTargets(width, height) {
    const gl = this.gl;
    if (this.targets && this.targets.width === width && this.targets.height === height) return;
    if (this.targets) {
      for (const texture of [
        this.targets.sceneColour,
        this.targets.sceneDepth,
        this.targets.volumeColour,
      ])
        gl.deleteTexture(texture);
      gl.deleteFramebuffer(this.targets.sceneFramebuffer);
      gl.deleteFramebuffer(this.targets.volumeFramebuffer);
    }
    const texture = (internal, format, type) => {
      const t = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, t);
      gl.texImage2D(gl.TEXTURE_2D, 0, internal, width, height, 0, format, type, null);
      // depth textures need NEAREST on WebGL2; colour is read texel for texel anyway
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      return t;
    };
    const sceneColour = texture(gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE);
    const sceneDepth = texture(gl.DEPTH24_STENCIL8, gl.DEPTH_STENCIL, gl.UNSIGNED_INT_24_8);
    const volumeColour = texture(gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE);
    const sceneFramebuffer = gl.createFramebuffer();
    this.bindFramebuffer(gl.FRAMEBUFFER, sceneFramebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, sceneColour, 0);
    gl.framebufferTexture2D(
      gl.FRAMEBUFFER,
      gl.DEPTH_STENCIL_ATTACHMENT,
      gl.TEXTURE_2D,
      sceneDepth,
      0,
    );
    const volumeFramebuffer = gl.createFramebuffer();
    this.bindFramebuffer(gl.FRAMEBUFFER, volumeFramebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, volumeColour, 0);
    this.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.targets = {
      width,
      height,
      sceneColour,
      sceneDepth,
      volumeColour,
      sceneFramebuffer,
      volumeFramebuffer,
    };
  }

  drawVolumes(viewarea, volumes) {
    const gl = this.gl;
    const { width, height } = this.targets;
    const view = viewarea.getViewMatrix();
    const projection = viewarea.getProjectionMatrix();
    // back to front, by the depth of each box centre
    const drawn = volumes
      .map(({ volume, description }) => {
        const model = volume.getCurrentTransform();
        const centre = view.mult(model).multMatrixPnt(new this.x3dom.fields.SFVec3f(0, 0, 0));
        return { volume, description, model, depth: centre.z };
      })
      .sort((a, b) => a.depth - b.depth);

    this.bindFramebuffer(gl.FRAMEBUFFER, this.targets.volumeFramebuffer);
    gl.viewport(0, 0, width, height);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.SCISSOR_TEST);
    gl.colorMask(true, true, true, true);
    gl.depthMask(false);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    for (const { volume, description, model } of drawn) {
      try {
        const modelToClip = projection.mult(view).mult(model);
        // the scene's lights, for the styles that shade (made only when a program reads them)
        const lights = () => sceneLights(this.x3dom, viewarea, model);
        this.drawVolume(
          description,
          { modelToClip, clipToModel: modelToClip.inverse(), lights },
          volume,
        );
      } catch (error) {
        showError(this.x3dElem, error.message);
      }
    }
    gl.disable(gl.BLEND);
    this.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, width, height);
    const present = this.program('presentFragment', {});
    gl.useProgram(present.program);
    this.bindTexture(0, this.targets.sceneColour, present.uniforms.u_scene);
    this.bindTexture(1, this.targets.volumeColour, present.uniforms.u_volumes);
    gl.uniform2f(present.uniforms.u_viewportSize, width, height);
    // a vertex array of our own with nothing enabled, so that no attribute array x3dom left
    // enabled in the default one is checked against this draw
    this.emptyArray ??= gl.createVertexArray();
    gl.bindVertexArray(this.emptyArray);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
    // hand the GL state back to x3dom as it expects it
    gl.useProgram(null);
    gl.depthMask(true);
    gl.enable(gl.DEPTH_TEST);
    this.context.stateManager.initStates();
  }

  bindTexture(unit, texture, location) {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.uniform1i(location, unit);
  }

  /** A vertex array of the unit cube (±0.5), 12 triangles wound counter-clockwise from outside. */
  boxArray(program) {
    if (this.box) return this.box;
    const gl = this.gl;
    const faces = [
      [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ],
      [
        [-1, 0, 0],
        [0, 0, 1],
        [0, 1, 0],
      ],
      [
        [0, 1, 0],
        [0, 0, 1],
        [1, 0, 0],
      ],
      [
        [0, -1, 0],
        [1, 0, 0],
        [0, 0, 1],
      ],
      [
        [0, 0, 1],
        [1, 0, 0],
        [0, 1, 0],
      ],
      [
        [0, 0, -1],
        [0, 1, 0],
        [1, 0, 0],
      ],
    ];
    const corners = [];
    for (const [normal, u, v] of faces) {
      const corner = (a, b) =>
        normal.map((n, axis) => 0.5 * n + 0.5 * a * u[axis] + 0.5 * b * v[axis]);
      corners.push(
        corner(-1, -1),
        corner(1, -1),
        corner(1, 1),
        corner(-1, -1),
        corner(1, 1),
        corner(-1, 1),
      );
    }
    const array = gl.createVertexArray();
    gl.bindVertexArray(array);
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(corners.flat()), gl.STATIC_DRAW);
    const location = gl.getAttribLocation(program, 'a_corner');
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.box = array;
    return array;
  }

  /**
   * The style program of a volume, built once per style tree (not every frame: the key leaves
   * out the tables' bytes); what it cannot draw is
   * said over the scene when it is built. A table set from script is keyed by its revision.
   */
  styleProgram(description) {
    const key = JSON.stringify(description.style, (name, value) =>
      ArrayBuffer.isView(value) ? undefined : value,
    );
    this.stylePrograms ??= new Map();
    const kept = this.stylePrograms.get(key);
    if (kept) return kept;
    const program = styleProgram(description.style, CHUNKS);
    if (this.stylePrograms.size >= 32) this.stylePrograms.clear();
    this.stylePrograms.set(key, program);
    for (const problem of program.problems) showError(this.x3dElem, problem);
    for (const name of description.unknown ?? [])
      showError(
        this.x3dElem,
        `${name} inside a VolumeData is not a node Canyon or x3dom knows; it is not drawn`,
      );
    return program;
  }

  /**
   * The level map of a volume with uneven levels and the scale of its slice coordinate, or null
   * (a wrong count is reported). A coarser level of a Zarr store (2^L grid slices a slice) keeps
   * the grid's map: its slice s spans the grid's slices 2^L s to 2^L (s + 1), so a slice
   * coordinate t of the grid is t · n / (2^L n') of the level's, n and n' their slice counts.
   */
  levels(description, layout, atlas) {
    const { levels } = description;
    if (levels.length === 0) return null;
    const increasing = levels.every((h, k) => Number.isFinite(h) && h > (k ? levels[k - 1] : 0));
    const slices = layout.numberOfSlices;
    const reduced = atlas.voxelScale ?? 1;
    if (Math.ceil(levels.length / reduced) !== slices || !increasing) {
      showError(
        this.x3dElem,
        `a VolumeData's levels must be ${slices} increasing heights above the box's bottom (one per slice), not ${levels.length}; its slices are drawn evenly spaced`,
      );
      return null;
    }
    return { ...this.textures.levelMap(levels), scale: levels.length / (reduced * slices) };
  }

  drawVolume(description, matrices, volume) {
    if (!description.url) {
      showError(
        this.x3dElem,
        'a VolumeData has no voxels: give it an ImageTextureAtlas (or an ImageTexture) in containerField "voxels"',
      );
      return;
    }
    const frame = this.textures.atlas(description.url);
    const next =
      description.blend > 0 && description.nextUrl !== description.url
        ? this.textures.atlas(description.nextUrl)
        : frame;
    for (const url of description.prefetch) this.textures.atlas(url);
    const gl = this.gl;
    const styles = this.styleProgram(description);
    const prepared = prepareStyles(styles, {
      textures: this.textures,
      // a store's coarser level: each step of its voxels crosses 2^level of the grid's, and the
      // transfer function's opacity is per grid voxel
      sampleDistance: description.sampleDistance * (frame.voxelScale ?? 1),
      frame: description.frame ?? 0,
      blend: description.blend,
    });
    if (frame.state !== 'ready' || next.state !== 'ready' || !prepared) return;
    const layout = resolveLayout(description.atlas, frame);
    if (typeof layout === 'string') throw new Error(`${description.url}: ${layout}`);
    this.checkMissing(description);
    // empty space is stepped over when one opacity map classifies (a second volume or a
    // shading style would see what it hides) one frame (a blend sees both)
    const only = styles.instances.length === 1 && styles.instances[0].module.kind === 'opacityMap';
    const visible = this.skipEmpty && only && next === frame ? prepared[0].visible : null;
    const source = this.prepareSource(description, {
      frame,
      next,
      layout,
      matrices,
      volume,
      visible,
    });
    if (source.waiting) return;
    const levels = this.levels(description, layout, frame);
    const skipping = visible && source.blocks && !levels ? { ...source.blocks, visible } : null;
    const { program, uniforms } = this.program(
      'volumeFragment',
      {
        MAX_STEPS: maxSteps(description, frame, layout),
        FRAME_BLEND: next !== frame,
        MASK_MISSING: source.mask,
        LEVELS: Boolean(levels),
        JITTER: description.jitter !== false,
        SKIP_EMPTY: Boolean(skipping),
        ...source.defines,
        ...styles.defines,
      },
      'boxVertex',
      { style: styles.source, source: CHUNKS[source.chunk] },
    );
    gl.useProgram(program);
    const binder = this.binder(uniforms);
    source.bind(binder);
    bindStyles(styles, prepared, binder.styles);
    this.bindRay(uniforms, { description, frame, layout, matrices, levels, skipping });
    this.drawBox(program);
    recordDraw(volume, source.detail);
  }

  /** The volume source that draws a frame (src/render/sources/), prepared for this view. */
  prepareSource(description, { frame, next, layout, matrices, volume, visible }) {
    const source = prepareSource({
      gl: this.gl,
      textures: this.textures,
      description,
      frame,
      next,
      layout,
      matrices,
      viewport: [this.targets.width, this.targets.height],
      visible: visible ?? [0, 1],
      volume,
      x3dElem: this.x3dElem,
      texture3D: this.useTexture3D,
    });
    if (!source)
      throw new Error(
        `${description.url}: a frame of a Zarr store draws only through 3D textures (not with ?canyon-atlas-2d)`,
      );
    return source;
  }

  /** Says (once) that a VolumeData's `missing` is neither of its two ways. */
  checkMissing(description) {
    if (description.missing !== 'mask' && description.missing !== 'occluded')
      showError(
        this.x3dElem,
        `a VolumeData's missing="${description.missing}" is neither "mask" nor "occluded"; its missing voxels are masked`,
      );
  }

  /**
   * How a program's textures are bound: a source's on the units it names, the styles' on the
   * units the ray caster leaves free.
   */
  binder(uniforms) {
    const gl = this.gl;
    const texture = (unit, target, bound, location) => {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(target, bound);
      gl.uniform1i(location, unit);
    };
    const units = [2, 7, 8, 9, 10, 11, 12, 13, 14];
    const styles = {
      gl,
      uniforms,
      texture: (location, bound, target = gl.TEXTURE_2D) => {
        const unit = units.shift();
        if (unit === undefined)
          throw new Error('the render styles need more textures than a GPU has');
        texture(unit, target, bound, location);
      },
    };
    return { gl, uniforms, texture, styles };
  }

  /** The ray caster's own uniforms: the box, the grid, the scene depth, the levels, the lights. */
  bindRay(uniforms, { description, frame, layout, matrices, levels, skipping }) {
    const gl = this.gl;
    if (levels) {
      this.bindTexture(6, levels.texture, uniforms.u_levelMap);
      gl.uniform1f(uniforms.u_levelMapSize, levels.entries);
      gl.uniform1f(uniforms.u_levelScale, levels.scale);
    }
    if (skipping) {
      gl.activeTexture(gl.TEXTURE0 + BLOCK_UNIT);
      gl.bindTexture(gl.TEXTURE_3D, skipping.texture);
      gl.uniform1i(uniforms.u_blocks, BLOCK_UNIT);
      gl.uniform3fv(uniforms.u_blockCount, skipping.count);
      gl.uniform2fv(uniforms.u_visible, skipping.visible);
    }
    if (uniforms.u_lightCount) {
      const { count, vectors, colours, spots } = matrices.lights();
      gl.uniform1i(uniforms.u_lightCount, count);
      gl.uniform4fv(uniforms['u_lightVector[0]'], vectors);
      gl.uniform3fv(uniforms['u_lightColour[0]'], colours);
      gl.uniform4fv(uniforms['u_lightSpot[0]'], spots);
    }
    this.bindTexture(3, this.targets.sceneDepth, uniforms.u_sceneDepth);
    gl.uniform1f(uniforms.u_frameBlend, description.blend);
    gl.uniform2f(uniforms.u_viewportSize, this.targets.width, this.targets.height);
    gl.uniformMatrix4fv(uniforms.u_clipToModel, false, matrices.clipToModel.toGL());
    gl.uniformMatrix4fv(uniforms.u_modelToClip, false, matrices.modelToClip.toGL());
    gl.uniform3fv(uniforms.u_boxSizeMC, description.boxSize);
    gl.uniform2fv(uniforms.u_tilePixels, tilePixels(frame, layout));
    gl.uniform3f(
      uniforms.u_atlasSlices,
      layout.slicesOverX,
      layout.slicesOverY,
      layout.numberOfSlices,
    );
    gl.uniform1f(uniforms.u_sampleDistanceVoxels, description.sampleDistance);
  }

  /** Draws the box's back faces: each covered pixel once, camera inside or out. */
  drawBox(program) {
    const gl = this.gl;
    gl.bindVertexArray(this.boxArray(program));
    gl.enable(gl.CULL_FACE);
    gl.cullFace(gl.FRONT);
    gl.frontFace(gl.CCW);
    gl.drawArrays(gl.TRIANGLES, 0, 36);
    // x3dom enables culling for solid shapes but never sets the face it culls: leave it the default
    gl.cullFace(gl.BACK);
    gl.disable(gl.CULL_FACE);
    gl.bindVertexArray(null);
  }
}

/** A frame's grid voxels along x and y: its atlas tiles' pixels. */
function tilePixels(frame, layout) {
  return [frame.width / layout.slicesOverX, frame.height / layout.slicesOverY];
}

/** The steps a ray through a frame may take: the box's diagonal in samples, rounded up to a limit. */
function maxSteps(description, frame, layout) {
  const [width, height] = tilePixels(frame, layout);
  const diagonal = Math.hypot(width, height, layout.numberOfSlices);
  const needed = Math.ceil(diagonal / description.sampleDistance) + 2;
  return STEP_LIMITS.find((limit) => limit >= needed) ?? STEP_LIMITS.at(-1);
}
