// Where a NetCDF grid lies on the Earth: PALM's global origin_x, origin_y and origin_z (its x, y
// and z coordinates are distances from them), its rotation_angle, and the CF grid mapping (a crs
// variable) when it names an EPSG code.

const EPSG_ATTRIBUTES = ['epsg_code', 'EPSG_code', 'epsg', 'EPSG'];
const WKT_ATTRIBUTES = ['crs_wkt', 'spatial_ref', 'esri_pe_string'];

/**
 * @returns {{ offset: number[], crs: string | null, notes: string[] }} offset: added to the
 *   origin of the x, y, z axes whose coordinates are metres from the model's origin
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
  const rotation = Number(global.rotation_angle);
  if (Number.isFinite(rotation) && rotation !== 0) {
    notes.push(
      `warning: ${nc.file}: rotation_angle ${rotation}° is not applied yet; the grid is drawn ` +
        'unrotated, north along y (buildings from other sources will not line up)',
    );
  }
  return { offset, crs: gridMappingCrs(nc, variable), notes };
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
  return null;
}
