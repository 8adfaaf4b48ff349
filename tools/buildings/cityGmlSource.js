// Buildings from CityGML 1.0, 2.0 and 3.0, parsed as a stream with a SAX parser (saxes): the file
// is read in chunks and each bldg:Building is handed on as soon as it closes, so memory holds one
// building at a time. DTDs are refused and entities never expanded, so an XML bomb or an external
// entity fails safely. Geometry: LoD2 (or else LoD1, else LoD3/4) polygons with their Roof, Wall
// and Ground semantics, or an LoD0 footprint extruded by measuredHeight.
import fs from 'node:fs';
import { SaxesParser } from 'saxes';
import { InputError } from '../support/InputError.js';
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
  // what the parse learns of the model as it goes: its CRS, the envelope's extent
  const model = {
    crs: null,
    extent: [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity],
    skipped: {},
  };
  return {
    format: 'citygml',
    /** known once the parse has passed the srsName (usually the CityModel's envelope) */
    get crs() {
      return model.crs;
    },
    get extent() {
      return Number.isFinite(model.extent[0]) ? model.extent : null;
    },
    skipped: model.skipped,
    choice:
      'geometry from LoD2 surfaces where present, else LoD1 solids, else LoD0 footprints × measuredHeight',
    async *buildings() {
      yield* readBuildings(file, model);
    },
  };
}

/**
 * The file's buildings, streamed: the file is parsed a chunk at a time, and the buildings that
 * closed in a chunk are handed on before the next is read.
 */
async function* readBuildings(file, model) {
  const decoder = xmlEncoding(file);
  const reading = buildingParser(file, model);
  const { parser, done } = reading;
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
  if (reading.count === 0) {
    throw new InputError(
      `${file}: no bldg:Building elements${reading.version ? ` in this CityGML ${reading.version} file` : ''}; is it a CityGML building model?`,
    );
  }
}

/**
 * A SAX parser that collects each top-level bldg:Building into `done` as it closes (null for one
 * without usable geometry), with the state of the parse: the open elements (`stack`), the
 * building, polygon and ring being read, the text of the element, the coordinates' dimension,
 * the buildings counted and the CityGML version.
 */
function buildingParser(file, model) {
  const parser = new SaxesParser({ position: true });
  const reading = {
    file,
    model,
    parser,
    done: [],
    stack: [],
    building: null, // the top-level bldg:Building being read
    buildingDepth: -1,
    polygon: null,
    ring: null,
    text: '',
    dimension: 3,
    count: 0,
    version: null,
  };
  parser.on('doctype', (doctype) => {
    if (/<!ENTITY/i.test(doctype))
      fail(
        reading,
        'the DTD declares entities; Canyon never expands them (an XML bomb or an external entity); remove the DOCTYPE',
      );
  });
  parser.on('error', (error) =>
    fail(reading, `not well-formed XML (${error.message.replace(/^.*?:\d+:\d+: /, '')})`),
  );
  parser.on('opentag', (node) => openTag(reading, node));
  parser.on('text', (chunk) => {
    reading.text += chunk;
  });
  parser.on('closetag', (node) => closeTag(reading, node));
  return reading;
}

function fail(reading, message) {
  throw new InputError(`${reading.file}:${reading.parser.line}: ${message}`);
}

/** An element opens: the version, CRS and dimension it names; a building, polygon or ring starts. */
function openTag(reading, node) {
  const { model, stack } = reading;
  const name = localName(node.name);
  stack.push(name);
  reading.text = '';
  if (reading.version === null && name === 'CityModel') {
    const namespace =
      Object.values(node.attributes).find((value) => /citygml\/(\d\.\d)$/.test(value)) ?? '';
    reading.version = /citygml\/(\d\.\d)$/.exec(namespace)?.[1] ?? 'unknown';
  }
  const srsName = node.attributes.srsName;
  if (srsName && model.crs === null) model.crs = horizontalCrs(epsgFromName(srsName)) ?? srsName;
  const srsDimension = node.attributes.srsDimension;
  if (srsDimension) reading.dimension = Number(srsDimension);
  const { building } = reading;
  if (name === 'Building' && !building) {
    reading.building = {
      id: node.attributes['gml:id'] ?? `building-${reading.count + 1}`,
      measuredHeight: null,
      polygons: [],
      parts: 0,
    };
    reading.buildingDepth = stack.length;
  } else if (name === 'BuildingPart' && building) building.parts++;
  else if (name === 'Polygon' && building)
    reading.polygon = { id: node.attributes['gml:id'] ?? null, rings: [], context: context(stack) };
  else if (name === 'LinearRing' && reading.polygon) reading.ring = [];
}

/** An element closes: its text read into the building or the extent; a building finished. */
function closeTag(reading, node) {
  const { model, stack } = reading;
  const name = localName(node.name);
  if (reading.building) closeBuildingTag(reading, node, name);
  if (
    name === 'lowerCorner' ||
    name === 'upperCorner' ||
    (name === 'pos' && stack.at(-2) === 'Envelope')
  ) {
    const values = reading.text.trim().split(/\s+/).map(Number);
    for (let axis = 0; axis < Math.min(3, values.length); axis++) {
      model.extent[axis] = Math.min(model.extent[axis], values[axis]);
      model.extent[axis + 3] = Math.max(model.extent[axis + 3], values[axis]);
    }
  }
  if (name === 'Building' && reading.building && stack.length === reading.buildingDepth) {
    reading.count++;
    reading.done.push(finishBuilding(reading.building, model.skipped));
    reading.building = null;
  }
  stack.pop();
  reading.text = '';
}

/** An element inside a building closes: coordinates into the ring, a ring or polygon done. */
function closeBuildingTag(reading, node, name) {
  const { building, polygon, ring, text } = reading;
  if ((name === 'posList' || name === 'pos' || name === 'coordinates') && ring) {
    const values = text
      .trim()
      .split(/[\s,]+/)
      .map(Number);
    if (values.some(Number.isNaN))
      fail(reading, `<${node.name}> holds something other than numbers`);
    const step = name === 'coordinates' ? 3 : reading.dimension;
    for (let n = 0; n + 1 < values.length; n += step)
      ring.push([values[n], values[n + 1], step > 2 ? values[n + 2] : 0]);
  } else if (name === 'LinearRing' && polygon && ring) {
    polygon.rings.push(ring);
    reading.ring = null;
  } else if (name === 'Polygon' && polygon) {
    building.polygons.push(polygon);
    reading.polygon = null;
  } else if (name === 'measuredHeight') {
    const uom = node.attributes.uom ?? '';
    building.measuredHeight = Number(text) * (/ft|foot|feet/i.test(uom) ? 0.3048 : 1);
  }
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
