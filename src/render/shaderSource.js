// Assembles GLSL ES 3.00 programs from the files in shaders/: `#include <name>` pulls in a chunk
// (an unknown one is an error that names it), features come in as #defines placed right after
// `#version` (which must come first). The define set is the program's cache key.

export function assembleShader(source, chunks, defines = {}) {
  const included = new Set();
  const resolve = (text, from) =>
    text.replace(/^[ \t]*#include\s+<([\w/-]+)>[ \t]*$/gm, (_, name) => {
      if (!(name in chunks))
        throw new Error(
          `${from}: #include <${name}>: no such shader chunk (known: ${Object.keys(chunks).join(', ')})`,
        );
      if (included.has(name)) return `// <${name}> already included`;
      included.add(name);
      return resolve(chunks[name], name);
    });
  const body = resolve(source, 'shader');
  const lines = Object.entries(defines)
    .filter(([, value]) => value !== false && value !== undefined && value !== null)
    .map(([name, value]) => (value === true ? `#define ${name}` : `#define ${name} ${value}`));
  return ['#version 300 es', ...lines, body].join('\n');
}

/** A stable key for a set of defines. */
export function definesKey(defines) {
  return Object.entries(defines)
    .filter(([, value]) => value !== false && value !== undefined && value !== null)
    .sort(([a], [b]) => a.localeCompare(b))
    .map(([name, value]) => `${name}=${value}`)
    .join(';');
}

/** Compiles and links a program; errors quote the source lines around the failing one. */
export function compileProgram(gl, vertexSource, fragmentSource) {
  const compile = (type, source) => {
    const shader = gl.createShader(type);
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(shader) ?? '';
      const line = Number(/ERROR: \d+:(\d+)/.exec(log)?.[1] ?? 0);
      const lines = source.split('\n');
      const context = lines
        .slice(Math.max(0, line - 4), line + 2)
        .map((text, n) => `${Math.max(1, line - 3) + n}: ${text}`)
        .join('\n');
      throw new Error(`shader compile error: ${log}\n${context}`);
    }
    return shader;
  };
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl.VERTEX_SHADER, vertexSource));
  gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragmentSource));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS))
    throw new Error(`shader link error: ${gl.getProgramInfoLog(program)}`);
  const uniforms = {};
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
  for (let n = 0; n < count; n++) {
    const { name } = gl.getActiveUniform(program, n);
    uniforms[name] = gl.getUniformLocation(program, name);
  }
  return { program, uniforms };
}
