// The composed style's renderer half (X3D ComposedVolumeStyle): its styles applied to each
// sample in turn, each given the colour the one before made. It has no GLSL file of its own:
// its chunk is the chain of calls, made here.
export const composedStyle = {
  kind: 'composed',
  role: 'sample',
  children(style) {
    return style.styles;
  },
  source(prefix, children) {
    const calls = children
      .filter(Boolean)
      .map((child) => `  colour = ${child.prefix}apply(colour, s);`);
    return `vec4 ${prefix}apply(vec4 colour, Sample s) {\n${calls.join('\n')}\n  return colour;\n}\n`;
  },
  prepare() {
    return {};
  },
  bind() {},
};
