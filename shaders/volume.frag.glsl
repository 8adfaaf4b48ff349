// The hybrid ray caster: one ray per pixel through a VolumeData's box, entering and leaving it
// analytically (perspective or orthographic, camera inside or out), ending at the opaque scene
// depth (a building hit point), stepping in voxels with opacity correction, compositing front to
// back with premultiplied alpha and stopping early once nearly opaque. Missing voxels are a mask.
// Defines: MAX_STEPS; FRAME_BLEND (mix two frames by u_frameBlend); TEXTURE_3D (the atlas copied
// into a 3D texture: one trilinear fetch a sample instead of two bilinear ones, the same values).
precision highp float;
precision highp sampler2D;
precision highp sampler3D;

uniform sampler2D u_atlas;
uniform sampler2D u_atlasNext;
uniform sampler3D u_volume;
uniform sampler3D u_volumeNext;
uniform float u_frameBlend;
uniform sampler2D u_transferFunction;
uniform sampler2D u_sceneDepth;
uniform vec2 u_viewportSize;
uniform mat4 u_clipToModel;
uniform vec3 u_boxSizeMC;
uniform vec2 u_tilePixels;
uniform vec3 u_atlasSlices;
uniform vec2 u_atlasSize;
uniform float u_sampleDistanceVoxels;
uniform vec2 u_window;
uniform vec2 u_visible;
uniform float u_opacityFactor;
uniform float u_lightFactor;

out vec4 fragColor;

#include <rayBox>
#include <depthReconstruction>
#include <sampleAtlas>
#include <transferFunction>
#include <composite>

vec2 sampleFrame(vec3 voxel, vec3 voxels) {
#ifdef TEXTURE_3D
  vec2 value = texture(u_volume, voxel / voxels).rg;
#ifdef FRAME_BLEND
  value = mix(value, texture(u_volumeNext, voxel / voxels).rg, u_frameBlend);
#endif
#else
  vec2 value = sampleAtlas(u_atlas, voxel, u_tilePixels, u_atlasSlices, u_atlasSize);
#ifdef FRAME_BLEND
  value = mix(value, sampleAtlas(u_atlasNext, voxel, u_tilePixels, u_atlasSlices, u_atlasSize), u_frameBlend);
#endif
#endif
  return value;
}

void main() {
  vec2 screen = gl_FragCoord.xy / u_viewportSize;
  vec2 ndc = screen * 2.0 - 1.0;
  vec3 nearMC = unprojectDepth(u_clipToModel, ndc, 0.0);
  vec3 farMC = unprojectDepth(u_clipToModel, ndc, 1.0);
  vec3 direction = farMC - nearMC;
  vec2 hit = rayBox(nearMC, direction, -0.5 * u_boxSizeMC, 0.5 * u_boxSizeMC);
  float entry = max(hit.x, 0.0);
  float exit = min(hit.y, 1.0);
  float depth = texture(u_sceneDepth, screen).r;
  if (depth < 1.0) {
    vec3 opaqueMC = unprojectDepth(u_clipToModel, ndc, depth);
    exit = min(exit, dot(opaqueMC - nearMC, direction) / dot(direction, direction));
  }
  if (exit <= entry) discard;

  vec3 voxels = vec3(u_tilePixels, u_atlasSlices.z);
  vec3 toVoxels = voxels / u_boxSizeMC;
  float lengthVoxels = length(direction * toVoxels) * (exit - entry);
  // (the small slack keeps a path of exactly n steps from rounding up to n + 1)
  float steps = max(1.0, ceil(lengthVoxels / u_sampleDistanceVoxels - 1e-3));
  float stepT = (exit - entry) / steps;
  float stepVoxels = lengthVoxels / steps;
  vec4 accumulated = vec4(0.0);
  for (int n = 0; n < MAX_STEPS; n++) {
    if (float(n) >= steps || accumulated.a >= 0.99) break;
    vec3 pointMC = nearMC + direction * (entry + (float(n) + 0.5) * stepT);
    vec3 voxel = (pointMC / u_boxSizeMC + 0.5) * voxels;
    vec2 value = sampleFrame(voxel, voxels);
    // fewer than half of the neighbours valid: a missing (building) voxel, contributing nothing
    if (value.y < 0.5) continue;
    float code = value.x / value.y * 255.0;
    vec4 sampleColour = classify(u_transferFunction, code, u_window, u_visible, u_opacityFactor, u_lightFactor);
    if (sampleColour.a <= 0.0) continue;
    accumulated = compositeFrontToBack(accumulated, sampleColour, stepVoxels);
  }
  fragColor = accumulated;
}
