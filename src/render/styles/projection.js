// The projection style's renderer half (X3D ProjectionVolumeStyle: MAX, MIN or AVERAGE intensity
// along the ray, grey): a define per type and the intensity threshold of local-maximum
// projection. Its GLSL is shaders/styles/projection.glsl.
export const projectionStyle = {
  kind: 'projection',
  role: 'ray',
  chunk: 'styles/projection',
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
