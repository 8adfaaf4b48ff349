// Buildings from CityJSON 1.0, 1.1 and 2.0 (one JSON document) and from CityJSON Text Sequences
// (.jsonl: a header line, then one CityJSONFeature per line, read line by line so memory holds
// one feature). Quantised vertices through `transform`; Solid, MultiSolid, CompositeSolid,
// MultiSurface and CompositeSurface geometry with semantic surfaces; BuildingParts folded into
// their Building; the LoD closest to 2 chosen per building.
import fs from 'node:fs';
import readline from 'node:readline';
import { InputError } from '../InputError.js';
import { epsgFromName, horizontalCrs } from './crs.js';
import { SURFACE_TYPES } from './buildingGeometry.js';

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
    transform: document.transform ?? null,
    extent: document.metadata?.geographicalExtent ?? null,
  };
}

/** @param {string} file a .json CityJSON file or a .jsonl CityJSON Text Sequence */
export async function openCityJsonBuildings(file) {
  if (!fs.existsSync(file)) throw new InputError(`${file}: no such file; check --buildings`);
  const sequence = /\.jsonl$/i.test(file);
  const skipped = {};
  const parse = (text, where) => {
    try {
      return JSON.parse(text);
    } catch (error) {
      throw new InputError(`${where}: not valid JSON (${error.message})`);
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
        const vertices = decodeVertices(document.vertices ?? [], header.transform);
        yield* buildingsOf(document.CityObjects ?? {}, vertices, skipped);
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
        const vertices = decodeVertices(feature.vertices ?? [], header.transform);
        yield* buildingsOf(feature.CityObjects ?? {}, vertices, skipped);
      }
    },
  };
}

function decodeVertices(vertices, transform) {
  if (!transform) return vertices;
  const [sx, sy, sz] = transform.scale;
  const [tx, ty, tz] = transform.translate;
  return vertices.map(([x, y, z]) => [x * sx + tx, y * sy + ty, z * sz + tz]);
}

function* buildingsOf(objects, vertices, skipped) {
  for (const [id, object] of Object.entries(objects)) {
    if (object.type !== 'Building') continue;
    const members = [
      object,
      ...(object.children ?? []).map((child) => objects[child]).filter(Boolean),
    ];
    const geometries = members.flatMap((member) => member.geometry ?? []);
    const lods = [...new Set(geometries.map((geometry) => String(geometry.lod)))];
    if (lods.length === 0) {
      skipped['buildings without geometry'] = (skipped['buildings without geometry'] ?? 0) + 1;
      continue;
    }
    // the LoD closest to 2 (2.2 before 1.3); ties towards the richer one
    const lod = lods.sort((a, b) => Math.abs(Number(a) - 2.2) - Math.abs(Number(b) - 2.2))[0];
    const surfaces = [];
    for (const geometry of geometries)
      if (String(geometry.lod) === lod) surfaces.push(...surfacesOf(geometry, vertices));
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

/** Flattens any CityJSON geometry into { semantic, rings } surfaces. */
function surfacesOf(geometry, vertices) {
  const types = geometry.semantics?.surfaces ?? [];
  const semanticOf = (index) =>
    index === null || index === undefined ? null : (SURFACE_TYPES[types[index]?.type] ?? 'other');
  const surface = (boundary, value) => ({
    semantic: semanticOf(value),
    rings: boundary.map((ring) => ring.map((v) => vertices[v])),
  });
  const values = geometry.semantics?.values;
  switch (geometry.type) {
    case 'MultiSurface':
    case 'CompositeSurface':
      return geometry.boundaries.map((boundary, s) => surface(boundary, values?.[s]));
    case 'Solid':
      return geometry.boundaries.flatMap((shell, h) =>
        shell.map((boundary, s) => surface(boundary, values?.[h]?.[s])),
      );
    case 'MultiSolid':
    case 'CompositeSolid':
      return geometry.boundaries.flatMap((solid, d) =>
        solid.flatMap((shell, h) =>
          shell.map((boundary, s) => surface(boundary, values?.[d]?.[h]?.[s])),
        ),
      );
    default:
      return [];
  }
}
