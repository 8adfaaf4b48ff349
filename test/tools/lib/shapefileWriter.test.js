import test from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import * as shapefile from 'shapefile';
import { ringArea, writePolygonShapefile } from '../../../tools/lib/shapefileWriter.js';
import { temporaryFolder } from '../../helpers/temporary.js';

const folder = temporaryFolder();

test('polygons with holes and several parts read back with the shapefile package', async () => {
  const base = path.join(folder, 'blocks');
  const square = (x, y, s) => [
    [x, y],
    [x + s, y],
    [x + s, y + s],
    [x, y + s],
  ];
  writePolygonShapefile(
    base,
    [
      {
        rings: [square(0, 0, 10), square(3, 3, 4)],
        properties: { id: 1, name: 'Courtyard', height: 12.5 },
      },
      {
        rings: [square(20, 0, 5), square(30, 0, 5)],
        properties: { id: 2, name: 'Zwei Häuser', height: 30 },
      },
    ],
    [
      { name: 'id', type: 'N', length: 4 },
      { name: 'name', type: 'C', length: 20 },
      { name: 'height', type: 'N', length: 6, decimals: 1 },
    ],
    'LOCAL_CS["local"]',
  );
  const collection = await shapefile.read(`${base}.shp`, `${base}.dbf`, { encoding: 'utf-8' });
  assert.equal(collection.features.length, 2);
  const [courtyard, pair] = collection.features;
  assert.deepEqual(courtyard.properties, { id: 1, name: 'Courtyard', height: 12.5 });
  assert.equal(pair.properties.name, 'Zwei Häuser');
  // the reader turns an outline with its hole into one polygon, two outlines into a multipolygon
  assert.equal(courtyard.geometry.type, 'Polygon');
  assert.equal(courtyard.geometry.coordinates.length, 2);
  const area = courtyard.geometry.coordinates.reduce(
    (sum, ring) => sum + Math.abs(ringArea(ring.slice(0, -1))),
    0,
  );
  assert.equal(area, 100 + 16);
  assert.equal(pair.geometry.type, 'MultiPolygon');
  assert.equal(pair.geometry.coordinates.length, 2);
});
