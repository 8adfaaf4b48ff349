// The projection style's renderer half (X3D ProjectionVolumeStyle: MAX, MIN or AVERAGE intensity
// along the ray, grey): a define per type and the intensity threshold of local-maximum
// projection. Its GLSL is shaders/styles/projection.glsl.
export const projectionStyle = {
  kind: 'projection',
  chunk: 'projectionStyle',
  prepare() {
    return {};
  },
  defines(style) {
    return { [`PROJECTION_${style.type}`]: true };
  },
  bind({ gl, uniforms }, prepared, style) {
    gl.uniform1f(uniforms.u_intensityThreshold, style.intensityThreshold);
  },
};
