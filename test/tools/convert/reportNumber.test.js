// Numbers in --inspect's report (tools/convert/reportNumber.js): the digits the values carry.
import test from 'node:test';
import assert from 'node:assert/strict';
import { reportCoordinate, reportNumber } from '../../../tools/convert/reportNumber.js';

test('float noise goes, the digits the values need stay', () => {
  // PALM's last output time, WRF's mean layer thickness, a float32 origin_z
  assert.equal(reportNumber(300.0550000000021), '300.055');
  assert.equal(reportNumber(60.602000000003954), '60.602');
  assert.equal(reportNumber(584.3747037037037), '584.3747');
  assert.equal(reportNumber(0.1 + 0.2), '0.3');
  assert.equal(reportNumber(2), '2');
  assert.equal(reportNumber(15384.61), '15384.61');
  assert.equal(reportNumber(-0.5), '-0.5');
  // on the scale of a list: noise about zero among times of 300 s reads 0
  assert.equal(reportNumber(1e-13, { scale: 300 }), '0');
  assert.equal(reportNumber(0), '0');
  assert.equal(reportNumber(null), '?');
  assert.equal(reportNumber(Infinity), 'Infinity');
});

test('map coordinates keep their millimetres: a UTM northing its decimetres', () => {
  assert.equal(reportCoordinate(5550398.2), '5550398.2');
  assert.equal(reportCoordinate(3455249), '3455249');
  assert.equal(reportCoordinate(-150000.0900649416), '-150000.09');
  assert.equal(reportCoordinate(232.27999877929688), '232.28');
  assert.equal(reportCoordinate(-179.875), '-179.875');
});
