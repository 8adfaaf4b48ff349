// The hybrid ray caster: one ray per pixel through a VolumeData's box, entering and leaving it
// analytically (perspective or orthographic, camera inside or out), ending at the opaque scene
// depth (a building hit point), stepping a fixed number of voxels (the last step partial). What a
// ray makes of its samples is the render style's chunk (<style>: the opacity map composites a
// classified table front to back and stops once nearly opaque; projections take the maximum …).
// Missing voxels are a mask.
// Defines: MAX_STEPS; FRAME_BLEND (mix two frames by u_frameBlend); TEXTURE_3D (the atlas copied
// into a 3D texture: one trilinear fetch a sample instead of two bilinear ones, the same values);
// MASK_MISSING (validity-weighted samples; without it, with TEXTURE_3D, a code-only texture whose
// missing voxels the opaque scene hides, filled beside the air so nothing bleeds); LEVELS
// (unevenly spaced slices: a table turns the height in the box into the slice coordinate);
// JITTER (each ray's first step a partial one of a length varying over the pixels); SKIP_EMPTY
// (a block of voxels whose codes the transfer function shows none of is stepped over whole);
// BRICKED (the volume streamed as bricks of several levels of detail through an indirection
// table, sampleBricks; with TEXTURE_3D, the pool its u_volume).
precision highp float;
precision highp sampler2D;
precision highp sampler3D;

uniform sampler2D u_atlas;
uniform sampler2D u_atlasNext;
uniform sampler3D u_volume;
uniform sampler3D u_volumeNext;
uniform float u_frameBlend;
uniform sampler2D u_sceneDepth;
uniform vec2 u_viewportSize;
uniform mat4 u_clipToModel;
uniform vec3 u_boxSizeMC;
uniform vec2 u_tilePixels;
uniform vec3 u_atlasSlices;
uniform vec2 u_atlasSize;
uniform float u_sampleDistanceVoxels;
uniform sampler2D u_levelMap;
uniform float u_levelMapSize;
// the level map's slice coordinate in this texture's (1 but for a store's coarser level)
uniform float u_levelScale;
uniform sampler3D u_blocks;
uniform vec3 u_blockCount;
uniform vec2 u_visible;
#ifdef BRICKED
uniform highp usampler3D u_bricks;
uniform highp usampler3D u_bricksNext;
uniform float u_brickSize;
uniform vec3 u_poolSize;
// the table's bricks (the grid's finest level's) along x, y, z
uniform ivec3 u_brickCount;
// the steps a ray may take from the last sample (the coarsest level of the bricks there), and
// the ray's step (texture coordinates), which bounds them by the brick's far side
float brickStride = 1.0;
float brickLeave = 1e9;
vec3 brickRayStep = vec3(0.0);
#endif

out vec4 fragColor;

#include <rayBox>
#include <depthReconstruction>
#include <sampleAtlas>
#ifdef BRICKED
#include <sampleBricks>
#endif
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

// position: texture coordinates of the volume (0..1 over the box)
vec2 sampleFrame(vec3 position, vec3 voxels) {
  position = volumeCoordinate(position);
#ifdef BRICKED
  float stride, leave;
  vec2 value = sampleBricks(u_volume, u_bricks, position, voxels, u_brickSize, u_poolSize, brickRayStep, stride, leave);
#ifdef FRAME_BLEND
  float strideNext, leaveNext;
  value = mix(value, sampleBricks(u_volumeNext, u_bricksNext, position, voxels, u_brickSize, u_poolSize, brickRayStep, strideNext, leaveNext), u_frameBlend);
  stride = min(stride, strideNext);
  leave = min(leave, leaveNext);
#endif
  brickLeave = leave;
#ifndef MASK_MISSING
  // the filled codes: valid wherever a brick is drawn
  value = vec2(value.x, value.x > 0.0 ? 1.0 : 0.0);
#endif
  brickStride = stride;
#elif defined(TEXTURE_3D) && !defined(MASK_MISSING)
  // codes only, the missing voxels beside valid ones filled: valid everywhere a ray goes
  float code = textureLod(u_volume, position, 0.0).r;
#ifdef FRAME_BLEND
  code = mix(code, textureLod(u_volumeNext, position, 0.0).r, u_frameBlend);
#endif
  vec2 value = vec2(code, 1.0);
#elif defined(TEXTURE_3D)
  vec2 value = textureLod(u_volume, position, 0.0).rg;
#ifdef FRAME_BLEND
  value = mix(value, textureLod(u_volumeNext, position, 0.0).rg, u_frameBlend);
#endif
#else
  vec3 voxel = position * voxels;
  vec2 value = sampleAtlas(u_atlas, voxel, u_tilePixels, u_atlasSlices, u_atlasSize);
#ifdef FRAME_BLEND
  value = mix(value, sampleAtlas(u_atlasNext, voxel, u_tilePixels, u_atlasSlices, u_atlasSize), u_frameBlend);
#endif
#endif
  return value;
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
  // whole steps (the small slack keeps a path of exactly n steps from becoming n + a sliver),
  // then one partial step for what is left
  float steps = floor(path + 1e-3);
  float rest = max(path - steps, 0.0);
  vec3 position = start + 0.5 * stepTC;
#ifdef SKIP_EMPTY
  float nextCheck = 0.0;
#endif
#ifdef BRICKED
  // strides of as many steps as the bricks' level allows (1 at full resolution, so a fully
  // refined volume is sampled where a whole texture would be), the last one partial
  float done = 0.0;
  float stride = 1.0;
  brickRayStep = stepTC;
#ifdef LEVELS
  // heights are not linear in the slices: the far side is found across x and y only
  brickRayStep.z = 0.0;
#endif
  for (int n = 0; n < MAX_STEPS; n++) {
    float left = path - done;
    if (left < 1e-3 || styleDone(state)) break;
    float advance = left >= stride - 1e-3 ? stride : left;
    vec3 at = start + (done + 0.5 * advance) * stepTC;
    Sample s = Sample(sampleFrame(at, voxels), at, rayDirection);
    if (advance == 1.0) styleSample(state, s);
    else styleSampleLast(state, s, advance);
    done += advance;
    // from the stride's end (half of it past the sample), whole steps inside the brick
    stride = clamp(floor(brickLeave - 0.5 * advance + 1e-3), 1.0, brickStride);
  }
  fragColor = styleEnd(state);
  return;
#endif
  for (int n = 0; n < MAX_STEPS; n++) {
    if (float(n) >= steps || styleDone(state)) break;
#ifdef SKIP_EMPTY
    if (float(n) >= nextCheck) {
      float blockAhead = blockSteps(position, stepTC);
      nextCheck = float(n) + abs(blockAhead);
      if (blockAhead > 0.0) {
        // an empty block: jump to where the ray leaves it (the loop's own step adds one)
        float jump = min(blockAhead, steps - float(n));
        n += int(jump) - 1;
        position += jump * stepTC;
        continue;
      }
    }
#endif
    styleSample(state, Sample(sampleFrame(position, voxels), position, rayDirection));
    position += stepTC;
  }
  if (rest > 1e-3 && !styleDone(state)) {
    vec3 last = start + (steps + 0.5 * rest) * stepTC;
    styleSampleLast(state, Sample(sampleFrame(last, voxels), last, rayDirection), rest);
  }
  fragColor = styleEnd(state);
}
