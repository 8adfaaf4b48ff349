// The usual fields (src/shared/usualFields.js): what --inspect suggests and the viewer opens first.
// The names and long names are those of the real files in ../shared/data (SOURCES.md), copied
// here as text, so this test needs no file.
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  defaultVariable,
  isAvoided,
  rankVariables,
  usualField,
  usualVariables,
} from '../../src/shared/usualFields.js';

/** wrf/wrf_d01_allvars_cropped.nc: its 3-D mass-grid variables in file order, and derived ones. */
const WRF = {
  names: ['CLDFRA', 'EL_PBL', 'H_DIABATIC', 'P', 'PB', 'PH', 'PHB', 'P_HYD', 'QCLOUD', 'QGRAUP'],
  longNames: {
    CLDFRA: 'CLOUD FRACTION',
    EL_PBL: 'Length scale from PBL',
    P: 'perturbation pressure',
    PB: 'BASE STATE PRESSURE',
    PH: 'perturbation geopotential',
    PHB: 'base-state geopotential',
    P_HYD: 'hydrostatic pressure',
    QVAPOR: 'Water vapor mixing ratio',
    T: 'perturbation potential temperature (θ − 300 K), as WRF writes T',
    TKE_PBL: 'TKE from PBL',
    U: 'x-wind component',
    V: 'y-wind component',
    W: 'z-wind component',
    theta: 'potential temperature (WRF T + 300 K)',
    tk: 'temperature, θ (p / 1000 hPa)^(R/cp) with p = P + PB',
    pressure: 'full model pressure (P + PB)',
  },
};
WRF.names.push('QVAPOR', 'T', 'TKE_PBL', 'U', 'V', 'W', 'theta', 'tk', 'pressure');

test('WRF: theta first, then tk, the wind, water vapour and pressure; no CLDFRA, T or P', () => {
  const expected = ['theta', 'tk', 'U', 'V', 'W', 'QVAPOR', 'pressure'];
  assert.deepEqual(usualVariables(WRF.names, { longNames: WRF.longNames, model: 'wrf' }), expected);
  // the long names alone say it (a dataset.json names no model)
  assert.deepEqual(usualVariables(WRF.names, { longNames: WRF.longNames }), expected);
  const ranked = rankVariables(WRF.names, { longNames: WRF.longNames, model: 'wrf' });
  assert.deepEqual(ranked.slice(0, 7), expected);
  assert.equal(ranked.at(-1), 'CLDFRA', 'a cloud fraction after every other variable');
  assert.equal(usualField('T', { longName: WRF.longNames.T }), null);
  assert.equal(usualField('T', { model: 'wrf' }), null);
});

test('PALM: theta, ta, u, v, w, q, e, p; not pcm_lad; its e is TKE, WRF E (Coriolis) is not', () => {
  const names = ['u', 'v', 'w', 'theta', 'q', 'e', 'p', 'ta', 'pcm_lad'];
  const units = { u: 'm/s', e: 'm2/s2', theta: 'K', ta: 'degree_', q: 'kg/kg', p: 'Pa' };
  const expected = ['theta', 'ta', 'u', 'v', 'w', 'q', 'e', 'p'];
  assert.deepEqual(usualVariables(names, { units, model: 'palm' }), expected);
  assert.deepEqual(usualVariables(names, { units }), expected);
  assert.equal(usualField('e', { units: 'm2/s2' }), 'turbulent kinetic energy');
  assert.equal(usualField('E', { units: 's-1', longName: 'Coriolis cosine latitude term' }), null);
  // PALM 4.0 chemistry: pt is θ; the species are there to add, not usual fields
  assert.deepEqual(usualVariables(['pt', 'kc_O3', 'kc_NO2']), ['pt']);
});

test('other conventions: GFS, met_em, ENVI-met; surface and 2-m values are not the field', () => {
  const gfs = [
    'Temperature_isobaric',
    'u-component_of_wind_isobaric',
    'Geopotential_height_isobaric',
  ];
  const longNames = { Temperature_isobaric: 'Temperature @ Isobaric surface' };
  assert.deepEqual(usualVariables(gfs, { longNames }), gfs.slice(0, 2));
  assert.deepEqual(usualVariables(['PRES', 'GHT', 'RH', 'VV', 'UU', 'TT']), [
    'TT',
    'UU',
    'VV',
    'RH',
    'PRES',
  ]);
  const envimet = ['Objects', 'Flow u', 'Wind Speed', 'Wind Speed Change', 'Air Temperature'];
  envimet.push('Air Temperature Delta', 'Potential Air Temperature', 'Spec. Humidity', 'TKE');
  assert.deepEqual(usualVariables(envimet), [
    'Potential Air Temperature',
    'Air Temperature',
    'Flow u',
    'Wind Speed',
    'Spec. Humidity',
    'TKE',
  ]);
  for (const [name, longName] of [
    ['T2', 'TEMP at 2 M'],
    ['TH2', 'POT TEMP at 2 M'],
    ['TSK', 'SURFACE SKIN TEMPERATURE'],
    ['U10', 'U at 10 M'],
    ['PSFC', 'SFC PRESSURE'],
  ])
    assert.equal(usualField(name, { longName }), null, name);
});

test('categories, masks and coordinates are avoided; a name such as "constructor" is harmless', () => {
  for (const name of ['LANDMASK', 'LU_INDEX', 'XLAT', 'building_id', 'vegetation_type', 'CLDFRA'])
    assert.ok(isAvoided(name), name);
  assert.ok(isAvoided('SEAICE', 'SEA ICE FLAG'));
  assert.ok(!isAvoided('QCLOUD', 'Cloud water mixing ratio'));
  assert.deepEqual(rankVariables(['LANDMASK', 'CLDFRA', 'foo', 'bar']), [
    'foo',
    'bar',
    'LANDMASK',
    'CLDFRA',
  ]);
  assert.deepEqual(rankVariables(['constructor', '__proto__', 'theta'], { model: 'constructor' }), [
    'theta',
    'constructor',
    '__proto__',
  ]);
});

test('defaultVariable: θ, else temperature, else the next usual field, never a cloud fraction', () => {
  const scalar = (longName, units = null) => ({ kind: 'scalar', longName, units });
  const wind = { kind: 'vector', components: ['u', 'v', 'w'] };
  // a WRF dataset converted with every variable, in the file's order
  const wrf = {
    variables: {
      CLDFRA: scalar('CLOUD FRACTION'),
      P: scalar('perturbation pressure', 'Pa'),
      T: scalar(WRF.longNames.T, 'K'),
      theta: scalar(WRF.longNames.theta, 'K'),
      wind,
    },
  };
  assert.equal(defaultVariable(wrf), 'theta');
  delete wrf.variables.theta;
  assert.equal(defaultVariable(wrf), 'P', 'an ordinary variable before the cloud fraction');
  const palm = { variables: { q: scalar('q', 'kg/kg'), ta: scalar('ta'), wind } };
  assert.equal(defaultVariable(palm), 'ta');
  assert.equal(
    defaultVariable({ variables: { cldfra: scalar('CLOUD FRACTION'), wind_speed: scalar(null) } }),
    'wind_speed',
  );
  // the converter's names for the sample, whatever the order
  assert.equal(
    defaultVariable({ variables: { no2: scalar('NO2'), temperature: scalar(null, 'K') } }),
    'temperature',
  );
  // nothing usual: the first scalar that is no category; only a cloud fraction: that
  assert.equal(defaultVariable({ variables: { mask: scalar(null), o3: scalar(null) } }), 'o3');
  assert.equal(defaultVariable({ variables: { CLDFRA: scalar('CLOUD FRACTION') } }), 'CLDFRA');
  assert.equal(defaultVariable({ variables: { a: scalar(null), b: scalar(null) } }), 'a');
  assert.equal(defaultVariable({ variables: { wind } }), null);
  assert.equal(defaultVariable({}), null);
});
