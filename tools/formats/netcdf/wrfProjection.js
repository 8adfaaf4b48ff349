// Where a WRF grid lies on the Earth: its map projection (the global MAP_PROJ with TRUELAT1,
// TRUELAT2, STAND_LON, MOAD_CEN_LAT and POLE_LAT, on WRF's sphere of radius 6370 km) as a proj4
// definition, and the grid's origin, the south-west corner of cell (0, 0), in that projection.
// The definitions are wrf-python's (its projection.py), so a grid reads the same there.
import proj4 from 'proj4';
import { printablePath } from '../../io/printable.js';

/** WRF's Earth: a sphere (module_model_constants EARTH_RADIUS_M). */
export const WRF_EARTH_RADIUS = 6370000;

const PROJECTIONS = {
  1: 'Lambert conformal',
  2: 'polar stereographic',
  3: 'Mercator',
  6: 'cylindrical equidistant (lat-lon)',
};

/**
 * The proj4 definition of a WRF (or WPS met_em) file's projection from its global attributes, or
 * null with the reason when Canyon cannot give one. No datum: WRF takes latitudes and longitudes
 * as they are onto its sphere, so buildings in WGS 84 degrees project without a datum shift
 * (+nadgrids=@null says so to PROJ, as wrf-python does).
 * @returns {{ crs: string | null, name: string, reason?: string }}
 */
export function wrfProjection(attributes) {
  const code = Number(attributes.MAP_PROJ);
  const name = PROJECTIONS[code] ?? `MAP_PROJ ${attributes.MAP_PROJ}`;
  const number = (key) => Number([attributes[key]].flat()[0]);
  const [truelat1, truelat2, standLon] = ['TRUELAT1', 'TRUELAT2', 'STAND_LON'].map(number);
  const sphere = `+a=${WRF_EARTH_RADIUS} +b=${WRF_EARTH_RADIUS} +units=m +nadgrids=@null +no_defs`;
  const needs = (values) => values.every(Number.isFinite);
  if (code === 1 && needs([truelat1, standLon])) {
    const second = Number.isFinite(truelat2) ? truelat2 : truelat1;
    const origin = Number.isFinite(number('MOAD_CEN_LAT')) ? number('MOAD_CEN_LAT') : truelat1;
    return {
      crs: `+proj=lcc +lat_1=${truelat1} +lat_2=${second} +lat_0=${origin} +lon_0=${standLon} ${sphere}`,
      name,
    };
  }
  if (code === 2 && needs([truelat1, standLon])) {
    const pole = truelat1 < 0 ? -90 : 90;
    return {
      crs: `+proj=stere +lat_0=${pole} +lat_ts=${truelat1} +lon_0=${standLon} ${sphere}`,
      name,
    };
  }
  if (code === 3 && needs([truelat1, standLon])) {
    return { crs: `+proj=merc +lat_ts=${truelat1} +lon_0=${standLon} ${sphere}`, name };
  }
  if (code === 6) {
    const poleLat = number('POLE_LAT');
    if (Number.isFinite(poleLat) && poleLat !== 90) {
      return { crs: null, name, reason: `its pole is rotated (POLE_LAT ${poleLat})` };
    }
    // DX and DY are metres along the equator of the sphere, as this projection's x and y are
    const centre = Number.isFinite(standLon) ? standLon : 0;
    return { crs: `+proj=eqc +lat_ts=0 +lat_0=0 +lon_0=${centre} ${sphere}`, name };
  }
  return { crs: null, name, reason: 'Canyon knows MAP_PROJ 1, 2, 3 and 6' };
}

/**
 * The CRS and horizontal origin of a WRF grid of nx × ny mass cells: the projected centre of
 * cell (0, 0) from XLONG/XLAT[0, 0] (or, without them, of the domain's centre CEN_LON/CEN_LAT
 * when the file holds the whole domain), less half a cell. Checked against the far corner
 * cell, which must lie where DX and DY put it.
 * @returns {{ crs: string | null, origin: number[] | null, notes: string[] }}
 */
export function wrfPlace(nc, [nx, ny]) {
  const { file, attributes } = nc;
  const projection = wrfProjection(attributes);
  const [dx, dy] = [Number(attributes.DX), Number(attributes.DY)];
  const fail = (reason) => ({
    crs: null,
    origin: null,
    notes: [
      `warning: ${printablePath(file)}: WRF ${projection.name}: ${reason}; the grid has no CRS ` +
        '(buildings from other sources will not line up; give --crs and --origin)',
    ],
  });
  if (!projection.crs) return fail(projection.reason);
  if (!(dx > 0 && dy > 0)) return fail('no DX and DY');
  const forward = proj4(projection.crs).forward;
  const corners = cellCoordinates(nc, nx, ny);
  let centre;
  if (corners) {
    centre = forward(corners.first);
    const far = forward(corners.last);
    const expected = [centre[0] + (nx - 1) * dx, centre[1] + (ny - 1) * dy];
    const off = Math.hypot(far[0] - expected[0], far[1] - expected[1]);
    if (!(off < 0.25 * Math.min(dx, dy))) {
      return fail(
        `XLONG/XLAT of cell (${nx - 1}, ${ny - 1}) lie ${Math.round(off)} m from where ` +
          `${projection.crs.split(' +a=')[0]} and DX, DY put them`,
      );
    }
  } else {
    const full = [
      Number(attributes['WEST-EAST_GRID_DIMENSION']) - 1,
      Number(attributes['SOUTH-NORTH_GRID_DIMENSION']) - 1,
    ];
    const lonLat = [Number(attributes.CEN_LON), Number(attributes.CEN_LAT)];
    if (full[0] !== nx || full[1] !== ny || !lonLat.every(Number.isFinite)) {
      return fail('no XLONG/XLAT, and the file is not the whole domain CEN_LON/CEN_LAT centre');
    }
    const middle = forward(lonLat);
    centre = [middle[0] - ((nx - 1) / 2) * dx, middle[1] - ((ny - 1) / 2) * dy];
  }
  return {
    crs: projection.crs,
    origin: [centre[0] - dx / 2, centre[1] - dy / 2],
    notes: [
      `${printablePath(file)}: grid: WRF ${projection.name} on the ${WRF_EARTH_RADIUS / 1000} km sphere, ` +
        `${projection.crs}; origin ${Math.round(centre[0] - dx / 2)},` +
        `${Math.round(centre[1] - dy / 2)} m, the south-west corner of cell (0, 0)` +
        (corners ? ' (from its XLONG/XLAT)' : ' (from CEN_LON/CEN_LAT)'),
    ],
  };
}

/** [lon, lat] of the centres of cells (0, 0) and (nx − 1, ny − 1), or null without XLONG/XLAT. */
function cellCoordinates(nc, nx, ny) {
  const read = (name) => {
    const variable = nc.variables.get(name);
    if (!variable) return null;
    const [sy, sx] = variable.shape.slice(-2);
    if (sx !== nx || sy !== ny) return null;
    // the first time step of (Time, south_north, west_east), or the plain (south_north, west_east)
    const fixed = Object.fromEntries(variable.shape.slice(0, -2).map((_, axis) => [axis, 0]));
    return nc.read(name, fixed);
  };
  const [lon, lat] = [read('XLONG') ?? read('XLONG_M'), read('XLAT') ?? read('XLAT_M')];
  if (!lon || !lat) return null;
  const last = nx * ny - 1;
  return { first: [Number(lon[0]), Number(lat[0])], last: [Number(lon[last]), Number(lat[last])] };
}
