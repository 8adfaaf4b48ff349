// Entry and exit parameters of the ray origin + t * direction through the axis-aligned box
// [boxMin, boxMax] (slab method); exit < entry when the ray misses. Works for any direction,
// including ones parallel to a face (division by zero gives the right infinities).
vec2 rayBox(vec3 origin, vec3 direction, vec3 boxMin, vec3 boxMax) {
  vec3 inverse = 1.0 / direction;
  vec3 t0 = (boxMin - origin) * inverse;
  vec3 t1 = (boxMax - origin) * inverse;
  vec3 nearest = min(t0, t1);
  vec3 farthest = max(t0, t1);
  float entry = max(max(nearest.x, nearest.y), nearest.z);
  float exit = min(min(farthest.x, farthest.y), farthest.z);
  return vec2(entry, exit);
}
