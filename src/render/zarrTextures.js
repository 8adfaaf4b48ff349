// A frame of a Zarr store on the GPU (src/shared/zarr/zarrFrames.js). A Canyon store (uint8
// codes in cubic bricks with their ranges) streams brick by brick at the level of detail the view
// needs (src/render/bricks/brickStream.js): the entry then only names its stream and frame.
// Others (a store written by xarray) are read whole, level by level: its coarsest level first,
// so the first image comes at once, then each finer level in turn up to the finest that fits
// the GPU's 3D textures and the page's budget for one frame, each replacing the one before and
// redrawn. Only 3D textures are made (a level may be larger than any 2D atlas): the entry's
// layout is nominal (one row of slices), for the ray caster's voxel counts. A frame let go of
// (evicted) stops refining.
import { debugSwitch, WHOLE_STORE_BUDGET } from '../shared/debugSwitches.js';
import { zarrFrameVolume, zarrLevels, parseZarrFrame } from '../shared/zarr/zarrFrames.js';
import { DEFAULT_BUDGET } from './bricks/brickPool.js';

// a frame read whole may take a quarter of the page's GPU memory for volumes (it, the next one
// blended with it, and two prefetched)
// bytes on the GPU per voxel: the code and validity (RG8) and the filled codes (R8)
const BYTES_PER_VOXEL = 3;

/** Loads `entry` (a VolumeTextures atlas entry of a store frame) level by level. */
export async function loadZarrFrame(textures, entry, budget = DEFAULT_BUDGET) {
  const { store, variable, time } = parseZarrFrame(entry.url);
  // the reference the bricks are compared with: the grid whole, as one texture, still bounded
  const whole = debugSwitch('canyon-whole-store');
  if (whole) budget = WHOLE_STORE_BUDGET;
  const stream = whole ? null : await textures.brickStream(store, variable);
  if (stream) {
    const [nx, ny, nz] = stream.grid.grid;
    Object.assign(entry, {
      bricks: stream,
      time,
      width: nx * nz,
      height: ny,
      layout: { numberOfSlices: nz, slicesOverX: nz, slicesOverY: 1, width: nx * nz, height: ny },
      state: 'ready',
    });
    textures.onChange(entry);
    return;
  }
  const levels = await zarrLevels(store, variable);
  const gl = textures.gl;
  const largest = gl.getParameter(gl.MAX_3D_TEXTURE_SIZE);
  const fits = ({ dimensions }) =>
    Math.max(...dimensions) <= largest &&
    dimensions.reduce((a, b) => a * b, 1) * BYTES_PER_VOXEL <= budget / 4;
  const finest = levels.findIndex(fits);
  if (finest < 0)
    throw new Error(
      `${store}: even the coarsest level of ${variable} (${levels.at(-1).dimensions.join(' × ')}) is more than this GPU's 3D textures (${largest}) or the frame budget (${budget / 4 / 2 ** 20} MB) take`,
    );
  for (let level = levels.length - 1; level >= finest && !entry.released; level--) {
    const { codes, dimensions } = await zarrFrameVolume(entry.url, level);
    if (entry.released) return;
    show(textures, entry, codes, dimensions, level, finest);
  }
}

/** Puts a level's codes into the entry's 3D textures, in place of a coarser level's. */
function show(textures, entry, codes, [nx, ny, nz], level, finest) {
  const voxels = new Uint8Array(codes.length * 2);
  for (let n = 0; n < codes.length; n++) {
    voxels[2 * n] = codes[n];
    voxels[2 * n + 1] = codes[n] === 0 ? 0 : 255;
  }
  const volume = textures.volumeTextures(voxels, codes, [nx, ny, nz]);
  const gl = textures.gl;
  if (gl.getError() === gl.OUT_OF_MEMORY)
    throw new Error(`the GPU has no memory left for ${entry.url} at level ${level}`);
  if (entry.volume) textures.deleteVolume(entry.volume);
  Object.assign(entry, {
    volume,
    texture: null,
    width: nx * nz,
    height: ny,
    layout: { numberOfSlices: nz, slicesOverX: nz, slicesOverY: 1, width: nx * nz, height: ny },
    level,
    // the finest level this frame will have (0 unless the budget stops it coarser)
    finestLevel: finest,
    // each voxel of this level spans 2^level of the grid's along each axis
    voxelScale: 2 ** level,
    state: 'ready',
  });
  textures.onChange(entry);
}
