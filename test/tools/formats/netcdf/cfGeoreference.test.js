import test from 'node:test';
import assert from 'node:assert/strict';
import { openNetcdf } from '../../../../tools/formats/netcdf/netcdfFile.js';
import { describeCfVariable } from '../../../../tools/formats/netcdf/cfVariable.js';
import { gridMappingCrs } from '../../../../tools/formats/netcdf/cfGeoreference.js';
import { sharedData } from '../../../helpers/sharedData.js';

const nc = (attributes, grid = {}) => ({
  variables: new Map([
    ['crs', { attributes }],
    [
      'lambert',
      {
        attributes: {
          crs_wkt: 'PROJCS["x",GEOGCS["y",AUTHORITY["EPSG","4326"]],AUTHORITY["EPSG","3035"]]',
        },
      },
    ],
  ]),
  grid,
});

test('the CRS from a grid mapping: epsg_code, a WKT authority (the outer one), none', () => {
  assert.equal(gridMappingCrs(nc({ epsg_code: 'EPSG:32633' }), { attributes: {} }), 'EPSG:32633');
  assert.equal(gridMappingCrs(nc({ epsg: 25833 }), { attributes: {} }), 'EPSG:25833');
  assert.equal(gridMappingCrs(nc({}), { attributes: { grid_mapping: 'lambert' } }), 'EPSG:3035');
  assert.equal(
    gridMappingCrs(nc({ grid_mapping_name: 'lambert_conformal_conic' }), { attributes: {} }),
    null,
  );
});

test('the CRS from UTM parameters of a transverse_mercator mapping, when no code is given', () => {
  const utm = (zone, extra = {}) => ({
    grid_mapping_name: 'transverse_mercator',
    longitude_of_central_meridian: 6 * zone - 183,
    latitude_of_projection_origin: 0,
    scale_factor_at_central_meridian: 0.9996,
    false_easting: 500000,
    false_northing: 0,
    inverse_flattening: 298.257223563,
    ...extra,
  });
  const crsOf = (attributes) => gridMappingCrs(nc(attributes), { attributes: {} });
  assert.equal(crsOf(utm(33)), 'EPSG:32633');
  assert.equal(crsOf(utm(19, { false_northing: 10000000 })), 'EPSG:32719');
  assert.equal(crsOf(utm(33, { inverse_flattening: 298.257222101 })), 'EPSG:25833');
  assert.equal(crsOf(utm(33, { scale_factor_at_central_meridian: 1 })), null);
  assert.equal(crsOf(utm(33, { longitude_of_central_meridian: 16 })), null);
});

const prague = sharedData('palm/cut_cell_topography_static');
test(
  'PALM static driver (Prague): the crs variable gives EPSG:32633, origin_x/y place the grid',
  { skip: prague.skip },
  async () => {
    const file = await openNetcdf(prague.file);
    const description = describeCfVariable(file, 'zt');
    assert.equal(description.grid.crs, 'EPSG:32633');
    assert.deepEqual(description.grid.spacing.slice(0, 2), [1, 1]);
    // x, y centres at 0.5, 1.5 … m from the origin: the first faces at origin_x, origin_y
    assert.deepEqual(description.grid.origin.slice(0, 2), [456052.4, 5550398.2]);
    file.close();
  },
);
