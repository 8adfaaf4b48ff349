// Streams buildings into a compact X3D file: per surface kind (roof, wall, ground) one Shape with
// an IndexedTriangleSet, welded vertices and per-vertex normals, started anew every 65 000
// vertices (so memory stays bounded and every mesh fits 16-bit indices). Each Shape carries the
// ids, heights and first triangle of its buildings as metadata, for picking. Geometry known to
// face outward (made by Canyon: extruded footprints, mask blocks) is written solid, so renderers
// cull its back faces (half the triangles drawn; x3dom's building pass takes about half the
// time); surfaces taken from a file, whose orientation is only trusted as a whole, stay
// two-sided in Shapes of their own.
import fs from 'node:fs';
import { triangleNormal } from './geometry/buildingGeometry.js';
import { collectGarbage } from '../support/collectGarbage.js';

const MAX_VERTICES = 65000;
// the most triangles added to a mesh at once: three vertices each, unwelded, fit one mesh
const PIECE_TRIANGLES = Math.floor(MAX_VERTICES / 3);
export const SURFACE_COLOURS = {
  roof: '0.72 0.34 0.26',
  wall: '0.86 0.84 0.8',
  ground: '0.4 0.4 0.4',
};

const chunkKey = (semantic, outward) => `${semantic}${outward ? '' : '-two-sided'}`;

class MeshChunk {
  constructor(semantic, outward) {
    this.semantic = semantic;
    this.outward = outward;
    this.positions = [];
    this.normals = [];
    this.indices = [];
    this.weld = new Map();
    this.buildings = [];
  }

  get vertexCount() {
    return this.positions.length / 3;
  }

  vertex(point, normal) {
    // millimetres and hundredths of the normal, as integers: toFixed was most of the time spent
    const key = `${Math.round(point[0] * 1000)},${Math.round(point[1] * 1000)},${Math.round(point[2] * 1000)},${Math.round(normal[0] * 100)},${Math.round(normal[1] * 100)},${Math.round(normal[2] * 100)}`;
    let index = this.weld.get(key);
    if (index === undefined) {
      index = this.vertexCount;
      this.weld.set(key, index);
      this.positions.push(point[0], point[1], point[2]);
      this.normals.push(normal[0], normal[1], normal[2]);
    }
    return index;
  }

  add(building, triangles) {
    this.buildings.push({
      id: building.id,
      height: building.height,
      firstTriangle: this.indices.length / 3,
    });
    for (const triangle of triangles) {
      const normal = triangleNormal(triangle);
      for (const point of triangle) this.indices.push(this.vertex(point, normal));
    }
  }
}

/**
 * Text XML 1.0 can hold: C0 controls (not allowed even as references) become their control
 * pictures (U+0001 as ␁, visible and harmless), noncharacters and lone surrogates U+FFFD.
 */
const xmlText = (text) =>
  String(text)
    // eslint-disable-next-line no-control-regex -- replacing control characters is the point
    .replace(/[\x00-\x1f\x7f]/g, (c) =>
      String.fromCharCode(0x2400 + (c === '\x7f' ? 0x21 : c.charCodeAt(0))),
    )
    .replace(
      /[\ufffe\uffff]|[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/g,
      '\ufffd',
    );

const escapeAttribute = (text) => xmlText(text).replace(/[<&']/g, (c) => `&#${c.charCodeAt(0)};`);

const number = (value, digits) => {
  const text = value.toFixed(digits);
  return text.includes('.') ? text.replace(/\.?0+$/, '') || '0' : text;
};

export class X3dBuildingsWriter {
  /**
   * @param {string} file
   * @param {{ crs: string|null, origin: number[], source: string }} frame written into the header
   */
  constructor(file, frame) {
    this.file = file;
    this.partial = `${file}.partial`;
    this.fd = fs.openSync(this.partial, 'w');
    this.chunks = {};
    this.shapes = 0;
    this.triangles = 0;
    this.buildings = 0;
    this.extent = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    this.write(
      `<?xml version="1.0" encoding="UTF-8"?>\n` +
        `<X3D profile='Interchange' version='3.3'>\n<head>\n` +
        `<meta name='generator' content='Canyon npm run convert'/>\n` +
        `<meta name='canyon:frame' content='metres east, north, up from the grid origin'/>\n` +
        `<meta name='canyon:crs' content='${escapeAttribute(frame.crs ?? 'local')}'/>\n` +
        `<meta name='canyon:origin' content='${frame.origin.join(' ')}'/>\n` +
        `<meta name='canyon:source' content='${escapeAttribute(frame.source)}'/>\n` +
        `</head>\n<Scene>\n<Group DEF='buildings'>\n`,
    );
  }

  write(text) {
    fs.writeSync(this.fd, text);
  }

  /**
   * Adds one building: { id, height } and its triangles by surface kind (local coordinates);
   * `outward`: every triangle is known to face out of the building (else drawn two-sided).
   * Returns whether it had any triangle.
   */
  add(building, triangles, options) {
    const steps = this.adding(building, triangles, options);
    let step;
    while (!(step = steps.next()).done);
    return step.value;
  }

  /**
   * The same, one mesh's worth of triangles at a time (a building of millions of triangles
   * spans several meshes, each within 16-bit indices): yields after each, so that the caller
   * may let signals and other work in; returns what add returns.
   */
  *adding(building, triangles, { outward = false } = {}) {
    let any = false;
    for (const semantic of Object.keys(SURFACE_COLOURS)) {
      const list = triangles[semantic];
      if (!list || list.length === 0) continue;
      any = true;
      const key = chunkKey(semantic, outward);
      for (let start = 0; start < list.length; start += PIECE_TRIANGLES) {
        const piece =
          list.length > PIECE_TRIANGLES ? list.slice(start, start + PIECE_TRIANGLES) : list;
        let chunk = this.chunks[key];
        if (chunk && chunk.vertexCount + 3 * piece.length > MAX_VERTICES) {
          this.flush(key);
          chunk = null;
        }
        chunk ??= this.chunks[key] = new MeshChunk(semantic, outward);
        chunk.add(building, piece);
        this.triangles += piece.length;
        this.grow(piece);
        yield;
      }
    }
    if (any) this.buildings++;
    return any;
  }

  /** Widens the extent to hold the triangles. */
  grow(triangles) {
    for (const triangle of triangles) {
      for (const point of triangle) {
        for (let axis = 0; axis < 3; axis++) {
          if (point[axis] < this.extent[axis]) this.extent[axis] = point[axis];
          if (point[axis] > this.extent[axis + 3]) this.extent[axis + 3] = point[axis];
        }
      }
    }
  }

  flush(key) {
    const chunk = this.chunks[key];
    if (!chunk || chunk.indices.length === 0) return;
    const { semantic } = chunk;
    const name = `${semantic}-${this.shapes++}`;
    const ids = chunk.buildings.map((b) => `"${xmlText(b.id).replace(/["\\]/g, '')}"`).join(' ');
    this.write(
      `<Shape DEF='${name}'>\n` +
        `<MetadataSet name='canyon:buildings' containerField='metadata'>` +
        `<MetadataString name='id' value='${escapeAttribute(ids)}' containerField='value'></MetadataString>` +
        `<MetadataFloat name='height' value='${chunk.buildings.map((b) => number(b.height ?? 0, 2)).join(' ')}' containerField='value'></MetadataFloat>` +
        `<MetadataInteger name='firstTriangle' value='${chunk.buildings.map((b) => b.firstTriangle).join(' ')}' containerField='value'></MetadataInteger>` +
        `</MetadataSet>\n` +
        `<Appearance><Material diffuseColor='${SURFACE_COLOURS[semantic]}'></Material></Appearance>\n` +
        `<IndexedTriangleSet solid='${chunk.outward}' normalPerVertex='true' index='${chunk.indices.join(' ')}'>\n` +
        `<Coordinate point='${chunk.positions.map((v) => number(v, 2)).join(' ')}'></Coordinate>\n` +
        `<Normal vector='${chunk.normals.map((v) => number(v, 3)).join(' ')}'></Normal>\n` +
        `</IndexedTriangleSet>\n</Shape>\n`,
    );
    this.chunks[key] = null;
    // the chunk's arrays and text are garbage now: free them before the next chunk grows
    collectGarbage();
  }

  /** Writes what is left and renames the file into place. */
  finish() {
    for (const key of Object.keys(this.chunks)) this.flush(key);
    this.write(`</Group>\n</Scene>\n</X3D>\n`);
    fs.closeSync(this.fd);
    fs.renameSync(this.partial, this.file);
    const extent = this.extent.map((value) => Math.round(value * 100) / 100);
    return { shapes: this.shapes, triangles: this.triangles, buildings: this.buildings, extent };
  }

  discard() {
    try {
      fs.closeSync(this.fd);
    } catch {
      // already closed
    }
    fs.rmSync(this.partial, { force: true });
  }
}
