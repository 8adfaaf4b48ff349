// The boundary-enhancement style's renderer half (X3D BoundaryEnhancementVolumeStyle): its
// retained and boundary opacities and the exponent of the gradient. Its GLSL is
// shaders/styles/boundaryEnhancement.glsl.
export const boundaryEnhancementStyle = {
  kind: 'boundaryEnhancement',
  role: 'sample',
  chunk: 'styles/boundaryEnhancement',
  prepare() {
    return {};
  },
  bind({ gl, uniform }, prepared, style) {
    gl.uniform1f(uniform('retained'), style.retainedOpacity);
    gl.uniform1f(uniform('boundary'), style.boundaryOpacity);
    gl.uniform1f(uniform('factor'), style.opacityFactor);
  },
};
