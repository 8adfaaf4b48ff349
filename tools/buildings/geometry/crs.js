// Coordinate reference systems of building sources: names as CityGML, CityJSON and users write
// them, the horizontal part of compound systems, definitions from the EPSG registry (epsg-index),
// WKT from .prj files, and reprojection with proj4.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import proj4 from 'proj4';
import { InputError } from '../../support/InputError.js';

const require = createRequire(import.meta.url);

/**
 * "EPSG:25833", "urn:ogc:def:crs:EPSG::25833", "urn:ogc:def:crs,crs:EPSG:6.12:25833,crs:EPSG:6.12:5783",
 * "http://www.opengis.net/def/crs/EPSG/0/2056" → "EPSG:25833" (the first, horizontal, code), or
 * null when the text names no EPSG code.
 */
export function epsgFromName(text) {
  // "EPSG::N", "EPSG:N", "EPSG:6.12:N" (a registry version between), ".../EPSG/0/N"
  const match = /EPSG(?::[\d.]*:|:|\/0\/|\/)(\d+)/i.exec(String(text ?? ''));
  return match ? `EPSG:${match[1]}` : null;
}

function registryEntry(code) {
  const number = code.split(':')[1];
  try {
    return JSON.parse(fs.readFileSync(require.resolve(`epsg-index/s/${number}.json`), 'utf8'));
  } catch {
    return null;
  }
}

/** The horizontal system of a compound one (EPSG:7415 → EPSG:28992); others as they are. */
export function horizontalCrs(code) {
  if (!code) return null;
  const entry = registryEntry(code);
  if (!entry || !/COMPOUND/i.test(entry.kind)) return code;
  const wkt = entry.wkt ?? '';
  const start = wkt.search(/(PROJCS|GEOGCS)\[/);
  if (start < 0) return code;
  // the first component, brackets balanced; its own AUTHORITY is the last one inside it
  let depth = 0;
  let end = start;
  for (; end < wkt.length; end++) {
    if (wkt[end] === '[') depth++;
    else if (wkt[end] === ']' && --depth === 0) break;
  }
  const authorities = [...wkt.slice(start, end + 1).matchAll(/AUTHORITY\["EPSG","(\d+)"\]/g)];
  return authorities.length > 0 ? `EPSG:${authorities.at(-1)[1]}` : code;
}

/** A proj4 definition for an EPSG code or a WKT text. */
export function crsDefinition(crs) {
  if (/^EPSG:\d+$/.test(crs)) {
    if (crs === 'EPSG:4326' || crs === 'EPSG:3857') return crs;
    const entry = registryEntry(crs);
    if (!entry) throw new InputError(`${crs}: not in the EPSG registry; check the code`);
    return entry.proj4 || entry.wkt;
  }
  return crs;
}

/** The EPSG code a .prj WKT stands for, when it is one we can tell; else the WKT itself. */
export function crsFromPrj(wkt) {
  const text = wkt.trim();
  const authority = /AUTHORITY\["EPSG","(\d+)"\]\]$/.exec(text);
  if (authority) return `EPSG:${authority[1]}`;
  if (/^GEOGCS\[/i.test(text) && /WGS[_ ]?(19)?84/i.test(text)) return 'EPSG:4326';
  // ESRI .prj files name their system instead of citing its code
  const name = /^PROJCS\["([^"]+)"/i.exec(text)?.[1] ?? '';
  let match;
  if ((match = /^ETRS_?(19)?89_UTM_Zone_(\d+)N$/i.exec(name)))
    return `EPSG:${25800 + Number(match[2])}`;
  if ((match = /^WGS_?(19)?84_UTM_Zone_(\d+)([NS])$/i.exec(name)))
    return `EPSG:${(match[3].toUpperCase() === 'N' ? 32600 : 32700) + Number(match[2])}`;
  if ((match = /^NAD_?(19)?83_UTM_Zone_(\d+)N$/i.exec(name)))
    return `EPSG:${26900 + Number(match[2])}`;
  return text;
}

/** Whether a system has angular (degree) coordinates. */
export function isGeographic(crs) {
  if (crs === 'EPSG:4326') return true;
  try {
    return (
      proj4.defs(crs)?.projName === 'longlat' ||
      new proj4.Proj(crsDefinition(crs)).projName === 'longlat'
    );
  } catch {
    return false;
  }
}

/** The WGS 84 UTM zone (EPSG:326NN north, 327NN south) of a longitude and latitude. */
export function utmZoneCrs(longitude, latitude) {
  const zone = Math.min(60, Math.max(1, Math.floor((longitude + 180) / 6) + 1));
  return `EPSG:${latitude >= 0 ? 32600 + zone : 32700 + zone}`;
}

/** A function [x, y] → [x, y] from one system to another (identity when they are the same). */
export function projector(from, to) {
  if (!from || !to || from === to) return (point) => point;
  let transform;
  try {
    transform = proj4(crsDefinition(from), crsDefinition(to));
  } catch (error) {
    throw new InputError(`cannot reproject from ${from.slice(0, 60)} to ${to}: ${error.message}`);
  }
  return (point) => transform.forward([point[0], point[1]]);
}
