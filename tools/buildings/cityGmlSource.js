// Buildings from CityGML 1.0, 2.0 and 3.0, parsed as a stream with a SAX parser (saxes): the file
// is read in chunks and each bldg:Building is handed on as soon as it closes, so memory holds one
// building at a time. DTDs are refused and entities never expanded, so an XML bomb or an external
// entity fails safely. Geometry: LoD2 (or else LoD1, else LoD3/4) polygons with their Roof, Wall
// and Ground semantics, or an LoD0 footprint extruded by measuredHeight.
import fs from 'node:fs';
import { SaxesParser } from 'saxes';
import { InputError } from '../lib/InputError.js';
import { epsgFromName, horizontalCrs } from './geometry/crs.js';
import { SURFACE_TYPES } from './geometry/buildingGeometry.js';

export const name = 'citygml';
export const describes = 'a CityGML file (.gml, .citygml, .xml)';

/** By its name. */
export function detect(file) {
  return /\.(gml|citygml|xml)$/i.test(file);
}

const CHUNK_BYTES = 1 << 20;
const LOD_PREFERENCE = [2, 1, 3, 4];

const localName = (name) => name.slice(name.indexOf(':') + 1);

function xmlEncoding(file) {
  const fd = fs.openSync(file, 'r');
  const head = Buffer.alloc(256);
  const read = fs.readSync(fd, head, 0, 256, 0);
  fs.closeSync(fd);
  const match = /encoding\s*=\s*["']([\w-]+)["']/i.exec(head.toString('latin1', 0, read));
  const label = (match?.[1] ?? 'utf-8').toLowerCase();
  try {
    return new TextDecoder(label);
  } catch {
    throw new InputError(`${file}: unknown XML encoding "${match[1]}"`);
  }
}

/** @param {string} file */
export async function open(file) {
  if (!fs.existsSync(file)) throw new InputError(`${file}: no such file; check --buildings`);
  let crs = null;
  const extent = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  const skipped = {};
  return {
    format: 'citygml',
    /** known once the parse has passed the srsName (usually the CityModel's envelope) */
    get crs() {
      return crs;
    },
    get extent() {
      return Number.isFinite(extent[0]) ? extent : null;
    },
    skipped,
    choice:
      'geometry from LoD2 surfaces where present, else LoD1 solids, else LoD0 footprints × measuredHeight',
    async *buildings() {
      const decoder = xmlEncoding(file);
      const parser = new SaxesParser({ position: true });
      const done = [];
      const stack = [];
      let building = null; // the top-level bldg:Building being read
      let buildingDepth = -1;
      let polygon = null;
      let ring = null;
      let text = '';
      let dimension = 3;
      let count = 0;
      let version = null;
      const fail = (message) => {
        throw new InputError(`${file}:${parser.line}: ${message}`);
      };
      parser.on('doctype', (doctype) => {
        if (/<!ENTITY/i.test(doctype))
          fail(
            'the DTD declares entities; Canyon never expands them (an XML bomb or an external entity); remove the DOCTYPE',
          );
      });
      parser.on('error', (error) =>
        fail(`not well-formed XML (${error.message.replace(/^.*?:\d+:\d+: /, '')})`),
      );
      parser.on('opentag', (node) => {
        const name = localName(node.name);
        stack.push(name);
        text = '';
        if (version === null && name === 'CityModel') {
          const namespace =
            Object.values(node.attributes).find((value) => /citygml\/(\d\.\d)$/.test(value)) ?? '';
          version = /citygml\/(\d\.\d)$/.exec(namespace)?.[1] ?? 'unknown';
        }
        const srsName = node.attributes.srsName;
        if (srsName && crs === null) crs = horizontalCrs(epsgFromName(srsName)) ?? srsName;
        const srsDimension = node.attributes.srsDimension;
        if (srsDimension) dimension = Number(srsDimension);
        if (name === 'Building' && !building) {
          building = {
            id: node.attributes['gml:id'] ?? `building-${count + 1}`,
            measuredHeight: null,
            polygons: [],
            parts: 0,
          };
          buildingDepth = stack.length;
        } else if (name === 'BuildingPart' && building) building.parts++;
        else if (name === 'Polygon' && building)
          polygon = { id: node.attributes['gml:id'] ?? null, rings: [], context: context(stack) };
        else if (name === 'LinearRing' && polygon) ring = [];
      });
      parser.on('text', (chunk) => {
        text += chunk;
      });
      parser.on('closetag', (node) => {
        const name = localName(node.name);
        if (building) {
          if ((name === 'posList' || name === 'pos' || name === 'coordinates') && ring) {
            const values = text
              .trim()
              .split(/[\s,]+/)
              .map(Number);
            if (values.some(Number.isNaN))
              fail(`<${node.name}> holds something other than numbers`);
            const step = name === 'coordinates' ? 3 : dimension;
            for (let n = 0; n + 1 < values.length; n += step)
              ring.push([values[n], values[n + 1], step > 2 ? values[n + 2] : 0]);
          } else if (name === 'LinearRing' && polygon && ring) {
            polygon.rings.push(ring);
            ring = null;
          } else if (name === 'Polygon' && polygon) {
            building.polygons.push(polygon);
            polygon = null;
          } else if (name === 'measuredHeight') {
            const uom = node.attributes.uom ?? '';
            building.measuredHeight = Number(text) * (/ft|foot|feet/i.test(uom) ? 0.3048 : 1);
          }
        }
        if (
          name === 'lowerCorner' ||
          name === 'upperCorner' ||
          (name === 'pos' && stack.at(-2) === 'Envelope')
        ) {
          const values = text.trim().split(/\s+/).map(Number);
          for (let axis = 0; axis < Math.min(3, values.length); axis++) {
            extent[axis] = Math.min(extent[axis], values[axis]);
            extent[axis + 3] = Math.max(extent[axis + 3], values[axis]);
          }
        }
        if (name === 'Building' && building && stack.length === buildingDepth) {
          count++;
          done.push(finishBuilding(building, skipped));
          building = null;
        }
        stack.pop();
        text = '';
      });
      const fd = fs.openSync(file, 'r');
      try {
        const buffer = Buffer.allocUnsafe(CHUNK_BYTES);
        for (;;) {
          const read = fs.readSync(fd, buffer, 0, CHUNK_BYTES, null);
          if (read === 0) break;
          parser.write(decoder.decode(buffer.subarray(0, read), { stream: true }));
          while (done.length > 0) {
            const next = done.shift();
            if (next) yield next;
          }
        }
        parser.write(decoder.decode());
        parser.close();
      } finally {
        fs.closeSync(fd);
      }
      while (done.length > 0) {
        const next = done.shift();
        if (next) yield next;
      }
      if (count === 0) {
        throw new InputError(
          `${file}: no bldg:Building elements${version ? ` in this CityGML ${version} file` : ''}; is it a CityGML building model?`,
        );
      }
    },
  };
}

/** The semantic surface and LoD a polygon lies in, from its ancestors. */
function context(stack) {
  let semantic = null;
  let lod = null;
  let footprint = false;
  for (let n = stack.length - 1; n >= 0; n--) {
    const name = stack[n];
    if (semantic === null && SURFACE_TYPES[name]) semantic = SURFACE_TYPES[name];
    const match = /^lod(\d)(\w+)$/.exec(name);
    if (lod === null && match) {
      lod = Number(match[1]);
      footprint = match[2] === 'FootPrint';
    }
    if (name === 'Building') break;
  }
  return { semantic, lod, footprint };
}

/** Chooses the building's geometry: the preferred LoD's surfaces, or an extruded footprint. */
function finishBuilding(building, skipped) {
  const byLod = new Map();
  const seen = new Set();
  for (const polygon of building.polygons) {
    if (polygon.rings.length === 0) continue;
    if (polygon.id) {
      if (seen.has(polygon.id)) continue;
      seen.add(polygon.id);
    }
    const { lod, footprint, semantic } = polygon.context;
    const key = footprint ? 'footprint' : (lod ?? 2);
    if (!byLod.has(key)) byLod.set(key, []);
    byLod.get(key).push({ semantic, rings: polygon.rings });
  }
  const lod = LOD_PREFERENCE.find((level) => byLod.has(level));
  if (lod !== undefined) {
    return {
      id: building.id,
      height: building.measuredHeight,
      parts: building.parts,
      lod,
      surfaces: byLod.get(lod),
    };
  }
  const footprints = byLod.get('footprint');
  if (footprints && building.measuredHeight > 0) {
    const base = Math.min(
      ...footprints.flatMap((surface) => surface.rings[0].map((point) => point[2])),
    );
    return {
      id: building.id,
      height: building.measuredHeight,
      parts: building.parts,
      lod: 0,
      footprint: { polygons: footprints.map((surface) => surface.rings), base },
    };
  }
  skipped['buildings without LoD0-2 geometry (or a footprint with measuredHeight)'] =
    (skipped['buildings without LoD0-2 geometry (or a footprint with measuredHeight)'] ?? 0) + 1;
  return null;
}
