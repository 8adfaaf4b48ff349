// Writes polygon shapefiles (.shp, .shx, .dbf, .prj, .cpg) as ESRI's specification describes:
// outer rings clockwise, holes counter-clockwise, every ring closed. Used by the sample generator
// and by tests that need footprints.
import fs from 'node:fs';
import { insideRing } from '../buildings/geometry/buildingGeometry.js';

const POLYGON = 5;

/**
 * @param {string} base path without extension
 * @param {{ rings: number[][][], properties: Record<string, number|string> }[]} records each ring
 *   [[x, y], …]; the first ring of a part is its outline, rings inside it are holes
 * @param {{ name: string, type: 'N' | 'C', length: number, decimals?: number }[]} fields
 * @param {string|null} prj WKT of the coordinate system
 */
export function writePolygonShapefile(base, records, fields, prj = null) {
  const contents = records.map((record) => polygonContent(record.rings));
  const box = boundingBox(records.flatMap((record) => record.rings.flat()));
  const shpLength = 100 + contents.reduce((sum, content) => sum + 8 + content.length, 0);
  const shp = Buffer.alloc(shpLength);
  const shx = Buffer.alloc(100 + 8 * records.length);
  writeHeader(shp, shpLength, box);
  writeHeader(shx, shx.length, box);
  let offset = 100;
  contents.forEach((content, n) => {
    shx.writeInt32BE(offset / 2, 100 + 8 * n);
    shx.writeInt32BE(content.length / 2, 104 + 8 * n);
    shp.writeInt32BE(n + 1, offset);
    shp.writeInt32BE(content.length / 2, offset + 4);
    content.copy(shp, offset + 8);
    offset += 8 + content.length;
  });
  const files = {
    shp,
    shx,
    dbf: dbase(
      records.map((record) => record.properties),
      fields,
    ),
    cpg: Buffer.from('UTF-8'),
    ...(prj ? { prj: Buffer.from(prj) } : {}),
  };
  for (const [extension, bytes] of Object.entries(files)) {
    fs.writeFileSync(`${base}.${extension}.partial`, bytes);
  }
  for (const extension of Object.keys(files))
    fs.renameSync(`${base}.${extension}.partial`, `${base}.${extension}`);
}

/** Signed area of a ring (positive = counter-clockwise). */
export function ringArea(ring) {
  let sum = 0;
  for (let n = 0; n < ring.length; n++) {
    const [x0, y0] = ring[n];
    const [x1, y1] = ring[(n + 1) % ring.length];
    sum += x0 * y1 - x1 * y0;
  }
  return sum / 2;
}

function polygonContent(rings) {
  // ESRI: outlines clockwise (negative area), holes counter-clockwise; closed rings
  const oriented = rings.map((ring, n) => {
    const open =
      ring[0][0] === ring.at(-1)[0] && ring[0][1] === ring.at(-1)[1] ? ring.slice(0, -1) : ring;
    const hole =
      n > 0 && rings.slice(0, n).some((outer) => insideRing(outer, open[0][0], open[0][1]));
    const clockwise = ringArea(open) < 0;
    const wanted = hole ? !clockwise : clockwise;
    const ordered = wanted ? open : [...open].reverse();
    return [...ordered, ordered[0]];
  });
  const points = oriented.flat();
  const content = Buffer.alloc(44 + 4 * oriented.length + 16 * points.length);
  content.writeInt32LE(POLYGON, 0);
  const box = boundingBox(points);
  box.forEach((value, n) => content.writeDoubleLE(value, 4 + 8 * n));
  content.writeInt32LE(oriented.length, 36);
  content.writeInt32LE(points.length, 40);
  let start = 0;
  oriented.forEach((ring, n) => {
    content.writeInt32LE(start, 44 + 4 * n);
    start += ring.length;
  });
  const base = 44 + 4 * oriented.length;
  points.forEach(([x, y], n) => {
    content.writeDoubleLE(x, base + 16 * n);
    content.writeDoubleLE(y, base + 16 * n + 8);
  });
  return content;
}

function boundingBox(points) {
  let [minX, minY, maxX, maxY] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of points) {
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  }
  return [minX, minY, maxX, maxY];
}

function writeHeader(buffer, byteLength, box) {
  buffer.writeInt32BE(9994, 0);
  buffer.writeInt32BE(byteLength / 2, 24);
  buffer.writeInt32LE(1000, 28);
  buffer.writeInt32LE(POLYGON, 32);
  box.forEach((value, n) => buffer.writeDoubleLE(value, 36 + 8 * n));
}

function dbase(rows, fields) {
  const recordLength = 1 + fields.reduce((sum, field) => sum + field.length, 0);
  const headerLength = 32 + 32 * fields.length + 1;
  const buffer = Buffer.alloc(headerLength + recordLength * rows.length + 1, 0x20);
  buffer.fill(0, 0, headerLength);
  const now = new Date();
  buffer.writeUInt8(0x03, 0);
  buffer.writeUInt8(now.getUTCFullYear() - 1900, 1);
  buffer.writeUInt8(now.getUTCMonth() + 1, 2);
  buffer.writeUInt8(now.getUTCDate(), 3);
  buffer.writeUInt32LE(rows.length, 4);
  buffer.writeUInt16LE(headerLength, 8);
  buffer.writeUInt16LE(recordLength, 10);
  buffer.writeUInt8(0x57, 29); // language driver: UTF-8 (the .cpg says so too)
  fields.forEach((field, n) => {
    const at = 32 + 32 * n;
    buffer.write(field.name.slice(0, 10), at, 'latin1');
    buffer.write(field.type, at + 11, 'latin1');
    buffer.writeUInt8(field.length, at + 16);
    buffer.writeUInt8(field.decimals ?? 0, at + 17);
  });
  buffer.writeUInt8(0x0d, headerLength - 1);
  rows.forEach((row, r) => {
    let at = headerLength + recordLength * r + 1;
    for (const field of fields) {
      const value = row[field.name];
      let text =
        value === undefined || value === null
          ? ''
          : field.type === 'N'
            ? Number(value).toFixed(field.decimals ?? 0)
            : String(value);
      if (Buffer.byteLength(text) > field.length)
        throw new RangeError(
          `DBF field ${field.name}: "${text}" is longer than ${field.length} bytes`,
        );
      text = field.type === 'N' ? text.padStart(field.length) : text;
      buffer.write(text, at, 'utf8');
      at += field.length;
    }
  });
  buffer.writeUInt8(0x1a, buffer.length - 1);
  return buffer;
}
