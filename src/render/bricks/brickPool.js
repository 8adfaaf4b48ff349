// The brick pool: one 3D texture of slots, each a brick with its apron (brickAssembly.js),
// within the page's memory budget for volumes, shared by every frame of a variable (the
// frames' indirection tables point into it, brickTable.js). Slots are reused least recently
// used first; the bricks the frames being drawn need are never given up for others. A second
// texture of the filled codes (`occluded`) is made only for volumes that ask for it.

/** The page's GPU memory for volumes: 512 MB unless the page says otherwise. */
export const DEFAULT_BUDGET = 512 * 2 ** 20;
const MASK_BYTES = 2;
const OCCLUDED_BYTES = 1;

export class BrickPool {
  /**
   * @param {WebGL2RenderingContext} gl @param {number} brick the bricks' edge
   * @param {number} wanted the most slots worth having (every brick of every level, a few
   *   frames of them) @param {number} budget bytes
   */
  constructor(gl, brick, wanted, budget = DEFAULT_BUDGET) {
    this.gl = gl;
    this.budget = budget;
    this.side = brick + 2;
    const perAxis = Math.floor(gl.getParameter(gl.MAX_3D_TEXTURE_SIZE) / this.side);
    const affordable = Math.floor(budget / (this.side ** 3 * (MASK_BYTES + OCCLUDED_BYTES)));
    const slots = Math.max(1, Math.min(wanted, affordable, perAxis ** 3));
    // layers of slots as square as they come, the last layer's spare slots few
    const z = Math.ceil(slots / perAxis ** 2);
    const layer = Math.ceil(slots / z);
    const y = Math.ceil(layer / perAxis);
    const x = Math.ceil(layer / y);
    this.slotsPerAxis = [x, y, z];
    this.capacity = slots;
    this.size = this.slotsPerAxis.map((n) => n * this.side);
    this.free = Array.from({ length: slots }, (_, n) => slots - 1 - n);
    // key → slot, least recently used first
    this.used = new Map();
    this.textures = { mask: null, occluded: null };
    this.texture('mask');
  }

  /** The pool's texture of a kind ('mask', RG8; 'occluded', R8), made when first asked for. */
  texture(kind) {
    if (this.textures[kind]) return this.textures[kind];
    const gl = this.gl;
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_3D, texture);
    const [internal] = kind === 'mask' ? [gl.RG8] : [gl.R8];
    gl.texStorage3D(gl.TEXTURE_3D, 1, internal, ...this.size);
    for (const filter of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER])
      gl.texParameteri(gl.TEXTURE_3D, filter, gl.LINEAR);
    for (const wrap of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R])
      gl.texParameteri(gl.TEXTURE_3D, wrap, gl.CLAMP_TO_EDGE);
    if (gl.getError() === gl.OUT_OF_MEMORY)
      throw new Error(`the GPU has no memory left for a brick pool of ${this.bytes() >> 20} MB`);
    this.textures[kind] = texture;
    // a pool made late holds none of the bricks already put into the other
    if (kind === 'occluded') this.evictAll();
    return texture;
  }

  /** Bytes the pool holds on the GPU. */
  bytes() {
    const voxels = this.size.reduce((a, b) => a * b, 1);
    return (
      voxels *
      ((this.textures.mask ? MASK_BYTES : 0) + (this.textures.occluded ? OCCLUDED_BYTES : 0))
    );
  }

  /** A resident brick's slot coordinates (marked used now), or null. */
  slotOf(key) {
    const slot = this.used.get(key);
    if (slot === undefined) return null;
    this.used.delete(key);
    this.used.set(key, slot);
    return this.coordinates(slot);
  }

  has(key) {
    return this.used.has(key);
  }

  get resident() {
    return this.used.size;
  }

  coordinates(slot) {
    const [x, y] = this.slotsPerAxis;
    return [slot % x, Math.floor(slot / x) % y, Math.floor(slot / (x * y))];
  }

  /**
   * Puts a brick's voxels (assembleSlot()) into its slot, or a free one, or the least recently
   * used one no frame being drawn needs (`kept`); false when every slot is needed.
   */
  put(key, voxels, kept) {
    let slot = this.used.get(key);
    if (slot === undefined) slot = this.free.pop();
    if (slot === undefined)
      for (const [old, candidate] of this.used)
        if (!kept.has(old)) {
          this.used.delete(old);
          slot = candidate;
          break;
        }
    if (slot === undefined) return false;
    this.used.delete(key);
    this.used.set(key, slot);
    const gl = this.gl;
    const origin = this.coordinates(slot).map((c) => c * this.side);
    const side = this.side;
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    for (const [kind, format, data] of [
      ['mask', gl.RG, voxels.mask],
      ['occluded', gl.RED, voxels.occluded],
    ]) {
      if (!this.textures[kind]) continue;
      gl.bindTexture(gl.TEXTURE_3D, this.textures[kind]);
      gl.texSubImage3D(
        gl.TEXTURE_3D,
        0,
        ...origin,
        side,
        side,
        side,
        format,
        gl.UNSIGNED_BYTE,
        data,
      );
    }
    return true;
  }

  evictAll() {
    for (const slot of this.used.values()) this.free.push(slot);
    this.used.clear();
  }

  delete() {
    for (const texture of Object.values(this.textures)) if (texture) this.gl.deleteTexture(texture);
    this.textures = { mask: null, occluded: null };
    this.evictAll();
  }
}
