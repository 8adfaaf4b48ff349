// The projection style's renderer half (X3D ProjectionVolumeStyle: MAX, MIN or AVERAGE intensity
// along the ray, grey): a define per type and the intensity threshold of local-maximum
// projection, and the colour of the projected value: grey, or through the style inside it (a
// Canyon extension). Its GLSL is shaders/styles/projection.glsl.
export const projectionStyle = {
  kind: 'projection',
  role: 'ray',
  chunk: 'styles/projection',
  children(style) {
    return style.style ? [style.style] : [];
  },
  source(prefix, [inside], chunks) {
    // the style's colour of the projected code, unpremultiplied and opaque (clear where it is)
    const colour = inside
      ? `  vec4 colour = ${inside.prefix}apply(vec4(0.0), Sample(vec2(intensity, 1.0), vec3(0.5), vec3(0.0, 0.0, 1.0)));
  return colour.a > 0.0 ? vec4(colour.rgb / colour.a, 1.0) : vec4(0.0);`
      : '  return vec4(vec3(intensity), 1.0);';
    return `vec4 ${prefix}colour(float intensity) {\n${colour}\n}\n${chunks[this.chunk].replaceAll('STYLE_', prefix)}`;
  },
  prepare() {
    return {};
  },
  defines(style) {
    return { [`PROJECTION_${style.type}`]: true };
  },
  bind({ gl, uniform }, prepared, style) {
    gl.uniform1f(uniform('intensityThreshold'), style.intensityThreshold);
  },
};
