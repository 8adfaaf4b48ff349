// The isosurface style's renderer half (X3D IsoSurfaceVolumeData): the surface values (given,
// or one value and every contourStepSize from it within 0..1, 16 at most), the gradient
// tolerance, and a style per surface, called from shaders/styles/isoSurface.glsl at the hit.
const MAX_SURFACES = 16;
// what a surface without a style of its own looks like: lit white (X3D: as if shaded)
const LIT = { kind: 'shaded', enabled: true, lighting: true, material: null };

export const isoSurfaceStyle = {
  kind: 'isoSurface',
  role: 'ray',
  chunk: 'styles/isoSurface',
  children(style) {
    return style.styles.length > 0 ? style.styles : [LIT];
  },
  source(prefix, places, chunks) {
    // a surface whose style is off is not drawn (no colour)
    const colourOf = (child) =>
      child
        ? `${child.prefix}apply(${child.classifies ? 'vec4(0.0)' : 'vec4(1.0)'}, s)`
        : 'vec4(0.0)';
    const calls = places.map(
      (child, n) => `  ${n < places.length - 1 ? `if (n == ${n}) ` : ''}return ${colourOf(child)};`,
    );
    // a surface's style: its own, or the last one for the rest
    const colour = `vec4 ${prefix}surfaceColour(int n, Sample s) {\n${calls.join('\n')}\n}\n`;
    return colour + chunks[this.chunk].replaceAll('STYLE_', prefix);
  },
  problems(style) {
    const problems = [];
    if (style.gradients)
      problems.push(
        'IsoSurfaceVolumeData gradients are not read by Canyon; its normals come from the codes',
      );
    if (surfaceValues(style).length === 0)
      problems.push('an IsoSurfaceVolumeData has no surfaceValues, so it draws nothing');
    return problems;
  },
  prepare() {
    return {};
  },
  bind({ gl, uniform }, prepared, style) {
    const values = surfaceValues(style);
    gl.uniform1fv(
      uniform('values[0]'),
      Float32Array.from({ length: MAX_SURFACES }, (_, n) => values[n] ?? 0),
    );
    gl.uniform1i(uniform('count'), values.length);
    gl.uniform1f(uniform('tolerance'), style.surfaceTolerance);
  },
};

/** The values of the surfaces: as given, or one and its steps within 0..1 (X3D). */
export function surfaceValues({ values, contourStepSize }) {
  const finite = values.filter(Number.isFinite);
  if (finite.length !== 1 || !(Math.abs(contourStepSize) > 0)) return finite.slice(0, MAX_SURFACES);
  const [first] = finite;
  const step = Math.abs(contourStepSize);
  const all = [first];
  for (let n = 1; all.length < MAX_SURFACES; n++) {
    const up = first + n * step;
    const down = first - n * step;
    if (up > 1 && down < 0) break;
    if (up <= 1) all.push(up);
    if (down >= 0 && all.length < MAX_SURFACES) all.push(down);
  }
  return all;
}
