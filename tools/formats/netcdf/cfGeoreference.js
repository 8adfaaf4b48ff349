// Where a NetCDF grid lies on the Earth: PALM's global origin_x, origin_y and origin_z (its x, y
// and z coordinates are distances from them), its rotation_angle, and the CF grid mapping (a crs
// variable) when it names an EPSG code or has UTM's parameters.

import { printablePath } from '../../io/printable.js';

const EPSG_ATTRIBUTES = ['epsg_code', 'EPSG_code', 'epsg', 'EPSG'];
const WKT_ATTRIBUTES = ['crs_wkt', 'spatial_ref', 'esri_pe_string'];

/**
 * @returns {{ offset: number[], crs: string | null, rotation: number | null, notes: string[] }}
 *   offset: added to the origin of the x, y, z axes whose coordinates are metres from the model's
 *   origin; rotation: degrees clockwise from north of the grid's y axis, about its origin
 */
export function georeference(nc, variable, cells) {
  const notes = [];
  const global = nc.attributes;
  const offset = ['origin_x', 'origin_y', 'origin_z'].map((key, a) => {
    const value = Number(global[key]);
    const axis = cells[a];
    const metres = axis?.centres && /^(m|meters?|metres?)$/i.test(axis.units);
    return metres && Number.isFinite(value) ? value : 0;
  });
  // PALM's rotation_angle: the model's y axis points that many degrees clockwise from north
  const angle = Number(global.rotation_angle);
  const rotation = Number.isFinite(angle) && angle % 360 !== 0 ? angle : null;
  if (rotation !== null) {
    notes.push(
      `grid: ${printablePath(nc.file)}: rotation_angle ${rotation}°: the grid's y axis points ${rotation}° ` +
        'clockwise from north; buildings from other sources are turned into its frame, and the ' +
        'viewer turns the grid so that north is up',
    );
  }
  return { offset, crs: gridMappingCrs(nc, variable), rotation, notes };
}

/** "EPSG:n" from the variable's grid_mapping (or a lone crs variable), else null. */
export function gridMappingCrs(nc, variable) {
  const named = String(variable.attributes.grid_mapping ?? '').split(/[\s:]+/)[0];
  const mapping = nc.variables.get(named) ?? nc.variables.get('crs');
  if (!mapping) return null;
  const attributes = mapping.attributes;
  for (const key of EPSG_ATTRIBUTES) {
    const code = /(\d{4,6})\s*$/.exec(String(attributes[key] ?? ''))?.[1];
    if (code) return `EPSG:${code}`;
  }
  for (const key of WKT_ATTRIBUTES) {
    // the outermost CRS's authority comes last in WKT 1 and WKT 2
    const codes = [
      ...String(attributes[key] ?? '').matchAll(/(?:AUTHORITY|ID)\[\s*"EPSG"\s*,\s*"?(\d+)"?/gi),
    ];
    if (codes.length > 0) return `EPSG:${codes[codes.length - 1][1]}`;
  }
  return utmFromParameters(attributes);
}

/**
 * A CF transverse_mercator mapping with UTM's parameters (scale 0.9996, false easting 500 km, a
 * zone's central meridian) as its EPSG code: WGS 84 / UTM (326zz north, 327zz south), or
 * ETRS89 / UTM (258zz) on the GRS 80 ellipsoid in zones 28 to 38 north.
 */
function utmFromParameters(attributes) {
  const number = (key) => Number([attributes[key]].flat()[0]);
  if (!/^transverse_mercator$/i.test(String(attributes.grid_mapping_name ?? ''))) return null;
  const meridian = number('longitude_of_central_meridian');
  const zone = (meridian + 183) / 6;
  const utm =
    Math.abs(number('scale_factor_at_central_meridian') - 0.9996) < 1e-9 &&
    number('false_easting') === 500000 &&
    Number.isInteger(zone) &&
    zone >= 1 &&
    zone <= 60 &&
    (number('latitude_of_projection_origin') || 0) === 0;
  if (!utm) return null;
  const south = number('false_northing') === 10000000;
  if (!south && (number('false_northing') || 0) !== 0) return null;
  const grs80 = Math.abs(number('inverse_flattening') - 298.257222101) < 1e-6;
  if (grs80 && !south && zone >= 28 && zone <= 38) return `EPSG:${25800 + zone}`;
  return `EPSG:${(south ? 32700 : 32600) + zone}`;
}
