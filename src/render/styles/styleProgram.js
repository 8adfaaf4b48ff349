// Puts a volume's render style (a tree: a composed style's list, a blended style's inner style)
// together into the ray caster's `<style>` chunk. Each style in the tree becomes an instance with
// a prefix of its own (s0_, s1_, …) on its functions and uniforms, so two opacity maps with two
// transfer functions live in one program; the styles inside another come first, so that it can
// call them. A style that is switched off is left out of a composition; one at the top, one that
// cannot be drawn, or a ray style inside a composition is replaced by the default opacity map,
// and the problem is said. The chunk's text is the program's cache key.
import { RENDER_STYLES, DEFAULT_STYLE } from './index.js';

const SAMPLE_PRELUDE = 'styles/rampColour';
const COMPOSITING_RAY = 'styles/compositingRay';

/**
 * @param {object | null} description the VolumeData's style description (null: the default)
 * @param {object} chunks the GLSL chunks by name (src/render/shaders.js)
 * @returns {{ source: string, defines: object, instances: object[], problems: string[] }}
 */
export function styleProgram(description, chunks) {
  const instances = [];
  const problems = [];
  const defines = {};
  const add = (style, nested) => {
    const module = RENDER_STYLES[style.kind];
    if (!module) {
      problems.push(
        `a VolumeData's render style ${style.kind.startsWith('<') ? style.kind : `"${style.kind}"`} is not drawn by Canyon (it draws ${Object.keys(RENDER_STYLES).join(', ')}); it is shown with the default opacity map`,
      );
      return add(DEFAULT_STYLE, nested);
    }
    if (nested && module.role === 'ray') {
      problems.push(
        `a ${style.kind} style draws whole rays and cannot be composed with others; it is left out`,
      );
      return null;
    }
    problems.push(...(module.problems?.(style) ?? []));
    // a style inside another that is off, or cannot be, is null in its place (a segment's
    // style keeps its number)
    const places = (module.children?.(style) ?? []).map((child) =>
      child.enabled === false ? null : add(child, true),
    );
    const children = places.filter(Boolean);
    const prefix = `s${instances.length}_`;
    const source = module.source
      ? module.source(prefix, places, chunks)
      : chunks[module.chunk].replaceAll('STYLE_', prefix);
    Object.assign(defines, module.defines?.(style) ?? {});
    const instance = {
      module,
      style,
      prefix,
      source,
      children,
      // whether it ignores the colour it is given: an opacity map, or a composition led by one
      classifies: Boolean(
        module.classifies ?? (module.role === 'sample' && children[0]?.classifies),
      ),
    };
    instances.push(instance);
    return instance;
  };
  const top = add(description?.enabled === false || !description ? DEFAULT_STYLE : description);
  // the styles inside any style may start from the X3D default colour
  const parts = [`#include <${SAMPLE_PRELUDE}>`, ...instances.map((instance) => instance.source)];
  if (top.module.role === 'sample') {
    const initial = top.classifies ? 'vec4(0.0)' : 'rampColour(s)';
    parts.push(
      `vec4 sampleColour(Sample s) {\n  return ${top.prefix}apply(${initial}, s);\n}\n`,
      `#include <${COMPOSITING_RAY}>`,
    );
  }
  return { source: parts.join('\n'), defines, instances, problems };
}

/** Each instance's GPU resources, or null while any of them loads. */
export function prepareStyles(program, context) {
  const prepared = [];
  for (const { module, style } of program.instances) {
    const resources = module.prepare(context, style);
    if (!resources) return null;
    prepared.push(resources);
  }
  return prepared;
}

/**
 * Binds each instance's uniforms and textures.
 * @param {object} binder { gl, uniforms (the program's, by full name), texture(location,
 *   texture, target) (binds on a free unit) }
 */
export function bindStyles(program, prepared, { gl, uniforms, texture }) {
  program.instances.forEach(({ module, style, prefix }, n) => {
    module.bind(
      {
        gl,
        uniform: (name) => uniforms[`${prefix}${name}`] ?? null,
        texture: (name, object, target) => texture(uniforms[`${prefix}${name}`], object, target),
      },
      prepared[n],
      style,
    );
  });
}
