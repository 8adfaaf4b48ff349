// Buildings from CityJSON 1.0, 1.1 and 2.0 (one JSON document) and from CityJSON Text Sequences
// (.jsonl: a header line, then one CityJSONFeature per line, read line by line so memory holds
// one feature). Quantised vertices through `transform`; Solid, MultiSolid, CompositeSolid,
// MultiSurface and CompositeSurface geometry with semantic surfaces; BuildingParts folded into
// their Building; the LoD closest to 2 chosen per building.
import fs from 'node:fs';
import readline from 'node:readline';
import { InputError } from '../support/InputError.js';
import { epsgFromName, horizontalCrs } from './geometry/crs.js';
import { SURFACE_TYPES } from './geometry/buildingGeometry.js';
import { printable } from '../io/printable.js';

export const name = 'cityjson';
export const describes = 'a CityJSON file (.json, .jsonl)';

/** By its name. */
export function detect(file) {
  return /\.(json|jsonl)$/i.test(file);
}

const VERSIONS = ['1.0', '1.1', '2.0'];

function checkHeader(file, document, line = null) {
  const where = line ? `${file}:${line}` : file;
  if (document?.type !== 'CityJSON')
    throw new InputError(`${where}: "type" is ${JSON.stringify(document?.type)}, not "CityJSON"`);
  const version = String(document.version ?? '');
  if (!VERSIONS.includes(version)) {
    throw new InputError(
      `${where}: CityJSON version ${JSON.stringify(document.version)} is not one Canyon reads (${VERSIONS.join(', ')}); upgrade it with cjio`,
    );
  }
  const reference = document.metadata?.referenceSystem;
  return {
    version,
    crs: reference ? (horizontalCrs(epsgFromName(reference)) ?? reference) : null,
    transform: checkTransform(where, document.transform),
    extent: document.metadata?.geographicalExtent ?? null,
  };
}

const isTriple = (value) =>
  Array.isArray(value) && value.length === 3 && value.every(Number.isFinite);

/** The quantisation `transform`, checked: scale and translate, three finite numbers each. */
function checkTransform(where, transform) {
  if (transform === undefined || transform === null) return null;
  if (isTriple(transform.scale) && isTriple(transform.translate)) return transform;
  throw new InputError(
    `${where}: "transform" is ${printable(JSON.stringify(transform) ?? String(transform))}; ` +
      'it needs "scale" and "translate", three numbers each (or no "transform" at all)',
  );
}

/** @param {string} file a .json CityJSON file or a .jsonl CityJSON Text Sequence */
export async function open(file) {
  if (!fs.existsSync(file)) throw new InputError(`${file}: no such file; check --buildings`);
  const sequence = /\.jsonl$/i.test(file);
  const skipped = {};
  const parse = (text, where) => {
    try {
      // a UTF-8 byte order mark (Windows editors write one) is no JSON, but welcome
      return JSON.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
    } catch (error) {
      // (the parser quotes the text around the fault: tabs and newlines escaped, on one line)
      throw new InputError(`${where}: not valid JSON (${printable(error.message, 160)})`);
    }
  };
  if (!sequence) {
    const document = parse(fs.readFileSync(file, 'utf8'), file);
    const header = checkHeader(file, document);
    return {
      format: `cityjson ${header.version}`,
      crs: header.crs,
      extent: header.extent,
      skipped,
      choice: 'geometry of the LoD closest to 2 of each building and its parts',
      async *buildings() {
        const vertices = decodeVertices(file, document.vertices ?? [], header.transform);
        yield* buildingsOf(file, document.CityObjects ?? {}, vertices, skipped);
      },
    };
  }
  const lines = readline.createInterface({
    input: fs.createReadStream(file, 'utf8'),
    crlfDelay: Infinity,
  });
  const iterator = lines[Symbol.asyncIterator]();
  const first = await iterator.next();
  if (first.done)
    throw new InputError(`${file}: the file is empty; expected a CityJSON header line`);
  const header = checkHeader(file, parse(first.value, `${file}:1`), 1);
  return {
    format: `cityjsonseq ${header.version}`,
    crs: header.crs,
    extent: header.extent,
    skipped,
    choice: 'geometry of the LoD closest to 2 of each building and its parts',
    async *buildings() {
      for (let line = 2; ; line++) {
        const next = await iterator.next();
        if (next.done) return;
        if (next.value.trim() === '') continue;
        const feature = parse(next.value, `${file}:${line}`);
        if (feature.type !== 'CityJSONFeature')
          throw new InputError(
            `${file}:${line}: "type" is ${JSON.stringify(feature.type)}, not "CityJSONFeature"`,
          );
        const where = `${file}:${line}`;
        const vertices = decodeVertices(where, feature.vertices ?? [], header.transform);
        yield* buildingsOf(where, feature.CityObjects ?? {}, vertices, skipped);
      }
    },
  };
}

/** The vertices in metres, each checked: three finite numbers (what boundaries index). */
function decodeVertices(where, vertices, transform) {
  if (!Array.isArray(vertices))
    throw new InputError(`${where}: "vertices" is not a list; expected [[x, y, z], …]`);
  const [sx, sy, sz] = transform?.scale ?? [1, 1, 1];
  const [tx, ty, tz] = transform?.translate ?? [0, 0, 0];
  return vertices.map((vertex, n) => {
    if (!isTriple(vertex))
      throw new InputError(
        `${where}: vertex ${n} is ${printable(JSON.stringify(vertex) ?? String(vertex), 60)}; ` +
          'every vertex must be three numbers [x, y, z]',
      );
    return [vertex[0] * sx + tx, vertex[1] * sy + ty, vertex[2] * sz + tz];
  });
}

function* buildingsOf(where, objects, vertices, skipped) {
  if (typeof objects !== 'object' || Array.isArray(objects))
    throw new InputError(`${where}: "CityObjects" is not an object of id: CityObject`);
  for (const [id, object] of Object.entries(objects)) {
    if (object?.type !== 'Building') continue;
    const children = Array.isArray(object.children) ? object.children : [];
    const members = [object, ...children.map((child) => objects[child]).filter(Boolean)];
    // (a geometry that is not an object is no geometry: counted as such below)
    const geometries = members
      .flatMap((member) => (Array.isArray(member.geometry) ? member.geometry : []))
      .filter((geometry) => geometry && typeof geometry === 'object');
    const lods = [...new Set(geometries.map((geometry) => String(geometry.lod)))];
    if (lods.length === 0) {
      skipped['buildings without geometry'] = (skipped['buildings without geometry'] ?? 0) + 1;
      continue;
    }
    // the LoD closest to 2 (2.2 before 1.3); ties towards the richer one
    const lod = lods.sort((a, b) => Math.abs(Number(a) - 2.2) - Math.abs(Number(b) - 2.2))[0];
    const surfaces = [];
    for (const geometry of geometries)
      if (String(geometry.lod) === lod)
        for (const surface of surfacesOf(
          geometry,
          vertices,
          `${where}: CityObject "${printable(id)}"`,
        ))
          surfaces.push(surface);
    const height = Number(object.attributes?.measuredHeight ?? object.attributes?.height);
    yield {
      id,
      height: height > 0 ? height : null,
      parts: members.length - 1,
      lod: Number(lod),
      surfaces,
    };
  }
}

/**
 * Flattens any CityJSON geometry into { semantic, rings } surfaces; boundaries that are not
 * nested lists, and vertex indices that are not whole numbers below the vertex count, are
 * errors naming the object (`where`).
 */
function surfacesOf(geometry, vertices, where) {
  const types = geometry.semantics?.surfaces ?? [];
  const semanticOf = (index) =>
    index === null || index === undefined ? null : (SURFACE_TYPES[types[index]?.type] ?? 'other');
  const list = (value, what) => {
    if (Array.isArray(value)) return value;
    throw new InputError(
      `${where}: a ${geometry.type} ${what} is ${printable(JSON.stringify(value) ?? String(value), 40)}, not a list; fix the geometry (cjio validate)`,
    );
  };
  const vertex = (index) => {
    if (Number.isInteger(index) && index >= 0 && index < vertices.length) return vertices[index];
    throw new InputError(
      `${where}: vertex index ${printable(JSON.stringify(index) ?? String(index), 40)} is not one of the ${vertices.length} vertices (0 to ${vertices.length - 1}); fix the geometry (cjio validate)`,
    );
  };
  const surface = (boundary, value) => ({
    semantic: semanticOf(value),
    rings: list(boundary, 'surface').map((ring) => list(ring, 'ring').map(vertex)),
  });
  const values = geometry.semantics?.values;
  const boundaries = () => list(geometry.boundaries, '"boundaries"');
  switch (geometry.type) {
    case 'MultiSurface':
    case 'CompositeSurface':
      return boundaries().map((boundary, s) => surface(boundary, values?.[s]));
    case 'Solid':
      return boundaries().flatMap((shell, h) =>
        list(shell, 'shell').map((boundary, s) => surface(boundary, values?.[h]?.[s])),
      );
    case 'MultiSolid':
    case 'CompositeSolid':
      return boundaries().flatMap((solid, d) =>
        list(solid, 'solid').flatMap((shell, h) =>
          list(shell, 'shell').map((boundary, s) => surface(boundary, values?.[d]?.[h]?.[s])),
        ),
      );
    default:
      return [];
  }
}
