// The hybrid ray caster: one ray per pixel through a VolumeData's box, entering and leaving it
// analytically (perspective or orthographic, camera inside or out), ending at the opaque scene
// depth (a building hit point), marching in strides of whole steps of a fixed number of voxels
// (the last one partial). Where the voxels come from is the volume source's chunk (<source>,
// src/render/sources/: a 2D atlas, a 3D texture or streamed bricks), which samples the frame and
// says how many steps its sample stands for; what a ray makes of its samples is the render
// style's chunk (<style>: the opacity map composites a classified table front to back and stops
// once nearly opaque; projections take the maximum …). Missing voxels are a mask.
// Defines: MAX_STEPS; FRAME_BLEND (mix two frames by u_frameBlend); MASK_MISSING
// (validity-weighted samples; without it, a code-only texture whose missing voxels the opaque
// scene hides, filled beside the air so nothing bleeds); LEVELS (unevenly spaced slices: a table
// turns the height in the box into the slice coordinate); JITTER (each ray's first step a partial
// one of a length varying over the pixels); SKIP_EMPTY (a block of voxels whose codes the
// transfer function shows none of is stepped over whole); SOURCE_STRIDES (the source's samples
// may stand for several steps: without it the stride is the constant 1, the loop's fast path);
// and the source's own.
precision highp float;
precision highp sampler2D;
precision highp sampler3D;

uniform float u_frameBlend;
uniform sampler2D u_sceneDepth;
uniform vec2 u_viewportSize;
uniform mat4 u_clipToModel;
uniform vec3 u_boxSizeMC;
uniform vec2 u_tilePixels;
uniform vec3 u_atlasSlices;
uniform float u_sampleDistanceVoxels;
uniform sampler2D u_levelMap;
uniform float u_levelMapSize;
// the level map's slice coordinate in this texture's (1 but for a store's coarser level)
uniform float u_levelScale;
uniform sampler3D u_blocks;
uniform vec3 u_blockCount;
uniform vec2 u_visible;

out vec4 fragColor;

#include <rayBox>
#include <depthReconstruction>
// the volume source (src/render/sources/): sourceSample, sourceRay, sourceStride
#include <source>
#include <transferFunction>

// a sample of the volume: (code-weighted sum, validity) as sampleFrame gives it, where it was
// taken (texture coordinates of the box, before the levels map them), and the ray's direction
// (unit, in the box's model coordinates, away from the eye)
struct Sample {
  vec2 value;
  vec3 position;
  vec3 direction;
};

#ifdef LEVELS
// the slice coordinate (0..1) of a height in the box (0..1), linear between the table's entries
float levelCoordinate(float height) {
  float x = clamp(height, 0.0, 1.0) * (u_levelMapSize - 1.0);
  float below = floor(x);
  float a = texelFetch(u_levelMap, ivec2(int(below), 0), 0).r;
  float b = texelFetch(u_levelMap, ivec2(int(min(below + 1.0, u_levelMapSize - 1.0)), 0), 0).r;
  return mix(a, b, x - below) * u_levelScale;
}
#endif

// the texture coordinates of a position in the box (0..1): its height made a slice coordinate
vec3 volumeCoordinate(vec3 position) {
#ifdef LEVELS
  position.z = levelCoordinate(position.z);
#endif
  return position;
}

// the sample (code-weighted sum, validity) at texture coordinates of the box (0..1)
vec2 sampleFrame(vec3 position, vec3 voxels) {
  return sourceSample(volumeCoordinate(position), voxels);
}

// the code (0..1) of the valid voxels about a position, or `fallback` where none is valid
float codeAt(vec3 position, float fallback) {
  vec2 value = sampleFrame(position, vec3(u_tilePixels, u_atlasSlices.z));
  return value.y > 0.01 ? value.x / value.y : fallback;
}

// The gradient of the codes at a position by central differences one voxel either way: xyz the
// unit normal in model coordinates, pointing from higher codes to lower ones (out of a warm
// blob, as a surface's normal), w the gradient's length in codes per voxel. Missing neighbours
// take the centre's code, so a building's face makes no gradient of its own.
vec4 gradientAt(vec3 position) {
  vec3 voxels = vec3(u_tilePixels, u_atlasSlices.z);
  float centre = codeAt(position, 0.0);
  vec3 perVoxel;
  for (int axis = 0; axis < 3; axis++) {
    vec3 offset = vec3(0.0);
    offset[axis] = 1.0 / voxels[axis];
    perVoxel[axis] = 0.5 * (codeAt(position + offset, centre) - codeAt(position - offset, centre));
  }
  // per voxel to per model unit along each axis
  vec3 model = perVoxel * voxels / u_boxSizeMC;
  float size = length(model);
  return vec4(size > 0.0 ? -model / size : vec3(0.0), length(perVoxel));
}

// the render style (src/render/styles/styleProgram.js): what a ray makes of its samples
#include <style>

// a fraction of a step in [0, 1) for a pixel: interleaved gradient noise (Jimenez 2014), even
// over neighbouring pixels and the same every frame
float jitter(vec2 pixel) {
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

#ifdef SKIP_EMPTY
// The whole steps from a position to leave its block, negative when the transfer function shows
// some of the block's codes (u_blocks: [min, max] per block, with a voxel's apron): then the
// block is sampled and not looked up again until the ray leaves it.
float blockSteps(vec3 position, vec3 stepTC) {
  vec3 block = min(floor(position * u_blockCount), u_blockCount - 1.0);
  // the ray's distance, in steps, to the block's far faces
  vec3 far = (block + step(0.0, stepTC)) / u_blockCount;
  vec3 along = (far - position) / stepTC;
  float leave = min(min(stepTC.x != 0.0 ? along.x : 1e9, stepTC.y != 0.0 ? along.y : 1e9),
                    stepTC.z != 0.0 ? along.z : 1e9);
  leave = max(1.0, ceil(leave));
  vec2 range = texelFetch(u_blocks, ivec3(block), 0).rg;
  return range.y >= u_visible.x && range.x <= u_visible.y ? -leave : leave;
}
#endif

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
  // the ray in texture coordinates (0..1 over the box), and its length in voxels
  vec3 start = (nearMC + direction * entry) / u_boxSizeMC + 0.5;
  vec3 span = direction * (exit - entry) / u_boxSizeMC;
  float lengthVoxels = length(span * voxels);
  vec3 stepTC = span * (u_sampleDistanceVoxels / lengthVoxels);
  vec3 rayDirection = normalize(direction);
  RayState state = styleBegin();
  float path = lengthVoxels / u_sampleDistanceVoxels;
  sourceRay(stepTC);
#ifdef JITTER
  // a partial first step of a length that varies from pixel to pixel (and not with time): the
  // whole steps after it no longer fall on the same depths in every ray, which turns the rings
  // a fixed step draws through smooth fields into fine noise; the path still adds up to its
  // length, so nothing is brighter or darker for it
  float first = min(jitter(gl_FragCoord.xy), path);
  if (first > 1e-3) {
    vec3 near = start + 0.5 * first * stepTC;
    styleSampleLast(state, Sample(sampleFrame(near, voxels), near, rayDirection), first);
  }
  start += first * stepTC;
  path -= first;
#endif
  // whole strides of as many steps as the source's sample stands for (1 but through a streamed
  // volume's coarse bricks; a constant where the source has no strides, so the loop does no
  // more a step than it must), then one partial step for what is left (the small slack keeps a
  // path of exactly n steps from becoming n and a sliver)
  float done = 0.0;
#ifdef SOURCE_STRIDES
  float stride = 1.0;
#else
  const float stride = 1.0;
#endif
#ifdef SKIP_EMPTY
  float nextCheck = 0.0;
#endif
  for (int n = 0; n < MAX_STEPS; n++) {
    if (done + stride > path + 1e-3 || styleDone(state)) break;
#ifdef SKIP_EMPTY
    if (done >= nextCheck) {
      float blockAhead = blockSteps(start + (done + 0.5) * stepTC, stepTC);
      nextCheck = done + abs(blockAhead);
      if (blockAhead > 0.0) {
        done += min(blockAhead, floor(path - done + 1e-3));
        continue;
      }
    }
#endif
    vec3 at = start + (done + 0.5 * stride) * stepTC;
    Sample s = Sample(sampleFrame(at, voxels), at, rayDirection);
#ifdef SOURCE_STRIDES
    if (stride == 1.0) styleSample(state, s);
    else styleSampleLast(state, s, stride);
    done += stride;
    stride = sourceStride(stride);
#else
    styleSample(state, s);
    done += 1.0;
#endif
  }
  float rest = path - done;
  if (rest > 1e-3 && !styleDone(state)) {
    vec3 last = start + (done + 0.5 * rest) * stepTC;
    styleSampleLast(state, Sample(sampleFrame(last, voxels), last, rayDirection), rest);
  }
  fragColor = styleEnd(state);
}
