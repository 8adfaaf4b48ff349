// The point (in the space the matrix maps clip coordinates to) seen at normalised device
// coordinates ndc with window depth in [0, 1], as the depth buffer stores it.
vec3 unprojectDepth(mat4 inverseProjection, vec2 ndc, float windowDepth) {
  vec4 point = inverseProjection * vec4(ndc, windowDepth * 2.0 - 1.0, 1.0);
  return point.xyz / point.w;
}
