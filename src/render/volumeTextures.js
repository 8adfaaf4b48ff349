// GPU textures for volumes, the GPU half of the frame sources (src/frames/): atlas frames (PNG
// atlases, or any source's volume, such as an NRRD's, packed into one, or a frame of a Zarr
// store, level by level or in bricks, as 3D textures only; decoded
// once into red = code, green = validity, so that missing voxels never bleed through filtering;
// on WebGL2 also copied into 3D textures, one fetch a sample, with and without the validity),
// transfer functions (from an image, a texture's pixels or a table, classified for the current
// opacity, light and step, resampled for nearest-entry reads), kept in a small cache so that
// playing frames does not reload them, and loaded in the background.
import { frameSource } from '../frames/index.js';
import { imagePixels } from '../frames/imagePixels.js';
import { loadZarrFrame } from './zarrTextures.js';
import { openBrickStream } from './bricks/brickStream.js';
import { atlasLayout, packAtlas } from '../shared/atlasLayout.js';
import { fillMissing } from '../shared/missingFill.js';
import { blockRanges } from '../shared/blockRanges.js';
import { levelMap } from '../shared/levels.js';
import {
  classifiedTable,
  rampTable,
  resampledTable,
  resamplingFactor,
} from '../shared/transferFunctions.js';

const MAX_FRAMES = 12;
// entries of a classified table after resampling (within WebGL2's smallest texture size limit)
const TABLE_ENTRIES = 2048;
// heights in a level map: fine enough that a layer a thousandth of the box tall keeps its place
const LEVEL_MAP_ENTRIES = 2048;

export class VolumeTextures {
  constructor(gl, onChange) {
    this.gl = gl;
    this.onChange = onChange;
    this.atlases = new Map();
    this.transferFunctions = new Map();
  }

  /**
   * Unpacking as the data is laid out, whatever another library sharing the context set: with
   * UNPACK_FLIP_Y_WEBGL or premultiplication on, WebGL2 refuses a 3D texture from an array.
   */
  unpackPlain(alignment) {
    const gl = this.gl;
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, alignment);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  }

  texture(
    width,
    height,
    format,
    internal,
    data,
    filter = this.gl.LINEAR,
    type = this.gl.UNSIGNED_BYTE,
  ) {
    const gl = this.gl;
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    this.unpackPlain(1);
    gl.texImage2D(gl.TEXTURE_2D, 0, internal, width, height, 0, format, type, data);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return texture;
  }

  /** The atlas of a URL: { state: 'loading' | 'ready' | 'error', texture, width, height, layout, error }. */
  atlas(url) {
    let entry = this.atlases.get(url);
    if (entry) {
      // most recently used last
      this.atlases.delete(url);
      this.atlases.set(url, entry);
      return entry;
    }
    entry = { kind: 'atlas', state: 'loading', url };
    this.atlases.set(url, entry);
    this.load(entry).catch((error) => {
      entry.state = 'error';
      entry.error = error.message;
      this.onChange(entry);
    });
    this.evict();
    return entry;
  }

  /** Loads a frame from its source (src/frames/): what it decodes, uploaded; a store's, by level. */
  async load(entry) {
    const source = frameSource(entry.url);
    if (source.kind === 'store') return loadZarrFrame(this, entry);
    const gl = this.gl;
    const largest = gl.getParameter(gl.MAX_TEXTURE_SIZE);
    const decoded = await source.decode(entry.url, { largest });
    if (decoded.volume) return this.uploadVolume(entry, decoded.volume);
    const image = decoded.atlas;
    if (image.width > largest || image.height > largest)
      throw new Error(
        `the atlas ${entry.url} is ${image.width}×${image.height} pixels, more than this GPU's ` +
          `largest texture (${largest}); convert a smaller or subsampled grid`,
      );
    const pixels = image.data;
    const coded = new Uint8Array(image.width * image.height * 2);
    for (let n = 0, p = 0; n < coded.length; n += 2, p += 4) {
      const code = pixels[p];
      coded[n] = code;
      coded[n + 1] = code === 0 || pixels[p + 3] === 0 ? 0 : 255;
    }
    entry.texture = this.texture(image.width, image.height, gl.RG, gl.RG8, coded);
    if (gl.getError() === gl.OUT_OF_MEMORY)
      throw new Error(`the GPU has no memory left for the atlas ${entry.url}; show fewer frames`);
    entry.coded = coded;
    entry.width = image.width;
    entry.height = image.height;
    entry.layout = image.layout;
    entry.state = 'ready';
    this.onChange(entry);
  }

  /**
   * A volume's codes (an NRRD volume of ImageTexture3D or PixelTexture3D, or any frame source's)
   * as an atlas entry like a PNG's, packed into the dataset contract's atlas with its layout.
   */
  uploadVolume(entry, { codes, sizes, spacings, name }) {
    let layout;
    try {
      layout = atlasLayout(sizes);
    } catch (error) {
      throw new Error(`${name}: ${error.message}`, { cause: error });
    }
    const gl = this.gl;
    const largest = gl.getParameter(gl.MAX_TEXTURE_SIZE);
    if (layout.width > largest || layout.height > largest)
      throw new Error(
        `${name} needs an atlas of ${layout.width}×${layout.height} pixels, more than this GPU's largest texture (${largest}); subsample it`,
      );
    const voxels = new Uint8Array(codes.length * 2);
    for (let n = 0; n < codes.length; n++) {
      voxels[2 * n] = codes[n];
      voxels[2 * n + 1] = codes[n] === 0 ? 0 : 255;
    }
    const coded = packAtlas(voxels, layout, 2);
    entry.texture = this.texture(layout.width, layout.height, gl.RG, gl.RG8, coded);
    entry.coded = coded;
    entry.width = layout.width;
    entry.height = layout.height;
    entry.layout = layout;
    entry.spacings = spacings;
    entry.state = 'ready';
    this.onChange(entry);
  }

  /**
   * The atlas as 3D textures, made once the layout is known (null for fractional tiles), both
   * trilinear and clamped (the bottom and top slices never blend with anything beyond them):
   * `mask`, RG8 code and validity, for validity-weighted samples that never bleed; and
   * `occluded`, R8 codes with the missing voxels beside valid ones filled from them
   * (fillMissing), for volumes whose missing voxels the opaque scene hides: one channel, about a
   * sixth faster a frame on SwiftShader.
   */
  volume(entry, layout) {
    if (entry.volume !== undefined) return entry.volume;
    const tileWidth = entry.width / layout.slicesOverX;
    const tileHeight = entry.height / layout.slicesOverY;
    const gl = this.gl;
    const depth = layout.numberOfSlices;
    // beyond the GPU's 3D textures the 2D atlas still draws (more slowly)
    const largest = gl.getParameter(gl.MAX_3D_TEXTURE_SIZE);
    const fits = Math.max(tileWidth, tileHeight, depth) <= largest;
    if (!Number.isInteger(tileWidth) || !Number.isInteger(tileHeight) || !entry.coded || !fits) {
      entry.volume = null;
      return null;
    }
    const voxels = new Uint8Array(tileWidth * tileHeight * depth * 2);
    for (let k = 0; k < depth; k++) {
      const column = (k % layout.slicesOverX) * tileWidth;
      const row = Math.floor(k / layout.slicesOverX) * tileHeight;
      for (let j = 0; j < tileHeight; j++) {
        const from = ((row + j) * entry.width + column) * 2;
        voxels.set(
          entry.coded.subarray(from, from + tileWidth * 2),
          (k * tileHeight + j) * tileWidth * 2,
        );
      }
    }
    const codes = new Uint8Array(voxels.length / 2);
    for (let n = 0; n < codes.length; n++) codes[n] = voxels[2 * n + 1] === 0 ? 0 : voxels[2 * n];
    entry.volume = this.volumeTextures(voxels, codes, [tileWidth, tileHeight, depth]);
    entry.coded = null;
    return entry.volume;
  }

  /**
   * The 3D textures of a volume (its interleaved code and validity, and its codes alone, both
   * i + nx (j + ny k)): `mask`, `occluded` (missing voxels filled from the air beside them) and
   * whether it is `complete` (no voxel missing).
   */
  volumeTextures(voxels, codes, [width, height, depth]) {
    const gl = this.gl;
    const texture3D = (internal, format, data) => {
      const texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_3D, texture);
      this.unpackPlain(1);
      gl.texImage3D(
        gl.TEXTURE_3D,
        0,
        internal,
        width,
        height,
        depth,
        0,
        format,
        gl.UNSIGNED_BYTE,
        data,
      );
      gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
      for (const wrap of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R])
        gl.texParameteri(gl.TEXTURE_3D, wrap, gl.CLAMP_TO_EDGE);
      return texture;
    };
    const filled = fillMissing(codes, [width, height, depth]);
    // the codes each block of 8³ can show (the filled ones: the mask's valid codes and more)
    const blocks = blockRanges(filled, [width, height, depth]);
    const blockTexture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_3D, blockTexture);
    this.unpackPlain(1);
    gl.texImage3D(
      gl.TEXTURE_3D,
      0,
      gl.RG8,
      ...blocks.count,
      0,
      gl.RG,
      gl.UNSIGNED_BYTE,
      blocks.ranges,
    );
    for (const filter of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER])
      gl.texParameteri(gl.TEXTURE_3D, filter, gl.NEAREST);
    return {
      mask: texture3D(gl.RG8, gl.RG, voxels),
      occluded: texture3D(gl.R8, gl.RED, filled),
      blocks: blockTexture,
      blockCount: blocks.count,
      // no missing voxel at all: the code texture is exact without any mask
      complete: !codes.includes(0),
    };
  }

  evict() {
    while (this.atlases.size > MAX_FRAMES) {
      const [url, entry] = this.atlases.entries().next().value;
      this.release(entry);
      this.atlases.delete(url);
    }
  }

  /** Frees an entry's textures (it may still be loading: a store's finer levels then stop). */
  release(entry) {
    entry.released = true;
    if (entry.texture) this.gl.deleteTexture(entry.texture);
    if (entry.volume) this.deleteVolume(entry.volume);
  }

  deleteVolume(volume) {
    for (const texture of [volume.mask, volume.occluded, volume.blocks])
      this.gl.deleteTexture(texture);
  }

  /**
   * The brick stream of a store's variable (src/render/bricks/brickStream.js), opened once, or
   * null when its arrays do not stream (read whole instead).
   */
  brickStream(store, variable) {
    const key = `${store}#${variable}`;
    this.streams ??= new Map();
    if (!this.streams.has(key)) {
      const opened = openBrickStream(store, variable).then((stream) => {
        if (stream)
          stream.onChange = (error) =>
            this.onChange(
              error
                ? { state: 'error', kind: 'bricks', error: `${store}: ${error.message}` }
                : { state: 'ready', kind: 'bricks' },
            );
        return stream;
      });
      opened.catch(() => this.streams.delete(key));
      this.streams.set(key, opened);
    }
    return this.streams.get(key);
  }

  /** The table of a volume's uneven levels (src/shared/levels.js) as a float texture, kept. */
  levelMap(levels) {
    const key = levels.join(' ');
    this.levelMaps ??= new Map();
    if (!this.levelMaps.has(key)) {
      const gl = this.gl;
      const map = levelMap(levels, LEVEL_MAP_ENTRIES);
      const texture = this.texture(map.length, 1, gl.RED, gl.R32F, map, gl.NEAREST, gl.FLOAT);
      this.levelMaps.set(key, { texture, entries: map.length });
    }
    return this.levelMaps.get(key);
  }

  /**
   * The transfer function of a style: its table set from script, the pixels of its texture (a
   * PixelTexture, a canvas), its image, or the ramp; a texture that cannot be read is said, and
   * the ramp drawn.
   */
  transferFunction(style) {
    // a table or pixels are the style's own: one kept per style, the latest revision
    const own = `table:${style.id}:`;
    const pixels = style.transferFunctionPixels;
    const table = style.table ?? pixels?.pixels ?? null;
    const revision = style.table ? style.revision : `pixels:${pixels?.revision}`;
    const url = style.transferFunctionUrl;
    const key = table ? `${own}${revision}` : (url ?? (style.transferFunctionError || 'ramp'));
    let entry = this.transferFunctions.get(key);
    if (entry) return entry;
    if (table) this.forget(own);
    if (table || !url) {
      entry = { state: 'ready', table: table ?? rampTable() };
      this.transferFunctions.set(key, entry);
      if (style.transferFunctionError)
        this.onChange({
          state: 'error',
          kind: 'transferFunction',
          error: style.transferFunctionError,
        });
      return entry;
    }
    entry = { state: 'loading', url };
    this.transferFunctions.set(key, entry);
    (async () => {
      const response = await fetch(entry.url);
      if (!response.ok)
        throw new Error(`cannot load the transfer function ${entry.url} (HTTP ${response.status})`);
      const image = await imagePixels(await response.blob());
      // the first row: N entries
      const row = image.data.subarray(0, image.width * 4);
      entry.table = new Uint8Array(row);
      entry.state = 'ready';
      this.onChange(entry);
    })().catch((error) => {
      entry.state = 'error';
      entry.error = error.message;
      this.onChange(entry);
    });
    return entry;
  }

  /** Deletes the transfer functions kept under a prefix (a style's earlier tables). */
  forget(prefix) {
    for (const [old, value] of this.transferFunctions) {
      if (!old.startsWith(prefix)) continue;
      for (const { texture } of value.classified?.values() ?? []) this.gl.deleteTexture(texture);
      this.transferFunctions.delete(old);
    }
  }

  /**
   * A loaded transfer function classified for a style's opacity and light factors and a step of
   * stepVoxels, resampled for nearest-entry reads: { texture (RGBA32F, premultiplied), entries (of the
   * table), factor (of the resampling) }; one per style (two styles may share an image with
   * different factors), made again only when one of them changes.
   */
  classified(entry, style, stepVoxels) {
    const x3dom = style.x3dom ? `${style.x3dom.opacityFactor}|${style.x3dom.lightFactor}` : '';
    const key = `${style.opacityFactor}|${style.lightFactor}|${stepVoxels}|${x3dom}`;
    entry.classified ??= new Map();
    const kept = entry.classified.get(style.id);
    if (kept?.key === key) return kept;
    const gl = this.gl;
    const table = classifiedTable(entry.table, { ...style, stepVoxels });
    const limit = Math.min(TABLE_ENTRIES, gl.getParameter(gl.MAX_TEXTURE_SIZE));
    const entries = table.length / 4;
    const factor = resamplingFactor(entries, limit);
    const values = resampledTable(table, factor);
    const texture = kept?.texture ?? gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    this.unpackPlain(4);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, entries * factor, 1, 0, gl.RGBA, gl.FLOAT, values);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    const classified = { key, texture, entries, factor, values };
    entry.classified.set(style.id, classified);
    return classified;
  }
}
