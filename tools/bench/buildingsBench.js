// Benchmark of the buildings conversion: buildings per second and peak RSS for the Zürich and
// Delft CityJSON files and the Lower Manhattan shapefile (from ../shared/data, when present),
// and for generated districts of 10 000 and 100 000 buildings as a shapefile and as a CityJSON
// Text Sequence, to show that memory stays bounded as the file grows (buildings stream).
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { writePolygonShapefile } from '../fixtures/shapefileWriter.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const shared = path.resolve(here, '../../../shared/data');

function run(out, file, heightUnit = '') {
  const output = execFileSync(
    process.execPath,
    [path.join(here, 'buildingsChild.js'), out, file, heightUnit],
    { encoding: 'utf8', maxBuffer: 1 << 24 },
  );
  fs.rmSync(out, { recursive: true, force: true });
  const result = JSON.parse(output.trim().split('\n').at(-1));
  return {
    buildingsPerSecond: Math.round(result.buildings / result.seconds),
    seconds: +result.seconds.toFixed(2),
    buildings: result.buildings,
    triangles: result.triangles,
    peakRssMB: Math.round(result.maxRssMB),
  };
}

/** n courtyard-free blocks with an L-shaped wing, on a square street grid, in local metres. */
function generated(folder, count) {
  const side = Math.ceil(Math.sqrt(count));
  const shp = path.join(folder, `district-${count}`);
  const jsonl = path.join(folder, `district-${count}.city.jsonl`);
  if (!fs.existsSync(`${shp}.shp`)) {
    const records = [];
    for (let n = 0; n < count; n++) {
      const x = (n % side) * 30;
      const y = Math.floor(n / side) * 30;
      records.push({
        rings: [
          [
            [x, y],
            [x + 20, y],
            [x + 20, y + 8],
            [x + 8, y + 8],
            [x + 8, y + 20],
            [x, y + 20],
          ],
        ],
        properties: { id: n + 1, height: 6 + (n % 13) * 3 },
      });
    }
    writePolygonShapefile(shp, records, [
      { name: 'id', type: 'N', length: 8 },
      { name: 'height', type: 'N', length: 5 },
    ]);
  }
  if (!fs.existsSync(jsonl)) {
    const fd = fs.openSync(`${jsonl}.partial`, 'w');
    fs.writeSync(
      fd,
      `${JSON.stringify({ type: 'CityJSON', version: '2.0', transform: { scale: [0.01, 0.01, 0.01], translate: [0, 0, 0] }, CityObjects: {}, vertices: [] })}\n`,
    );
    for (let n = 0; n < count; n++) {
      const x = (n % side) * 3000;
      const y = Math.floor(n / side) * 3000;
      const h = (6 + (n % 13) * 3) * 100;
      const vertices = [
        [x, y, 0],
        [x + 2000, y, 0],
        [x + 2000, y + 2000, 0],
        [x, y + 2000, 0],
        [x, y, h],
        [x + 2000, y, h],
        [x + 2000, y + 2000, h],
        [x, y + 2000, h],
      ];
      const boundaries = [
        [
          [[0, 3, 2, 1]],
          [[4, 5, 6, 7]],
          [[0, 1, 5, 4]],
          [[1, 2, 6, 5]],
          [[2, 3, 7, 6]],
          [[3, 0, 4, 7]],
        ],
      ];
      const semantics = {
        surfaces: [{ type: 'GroundSurface' }, { type: 'RoofSurface' }, { type: 'WallSurface' }],
        values: [[0, 1, 2, 2, 2, 2]],
      };
      const id = `b${n + 1}`;
      fs.writeSync(
        fd,
        `${JSON.stringify({ type: 'CityJSONFeature', id, CityObjects: { [id]: { type: 'Building', geometry: [{ type: 'Solid', lod: '1.2', boundaries, semantics }] } }, vertices })}\n`,
      );
    }
    fs.closeSync(fd);
    fs.renameSync(`${jsonl}.partial`, jsonl);
  }
  return { shp: `${shp}.shp`, jsonl };
}

export async function buildingsBench({ work = '.bench' } = {}) {
  const folder = path.join(work, 'buildings');
  fs.mkdirSync(folder, { recursive: true });
  const out = path.join(folder, 'out');
  const result = { part: 'buildings' };
  const real = [
    ['zurichCityJson', 'cityjson/zurich_subset_lod2.json'],
    ['delftCityJson', 'cityjson/delft.json'],
    ['manhattanShapefile', 'shapefile/nyc_lower_manhattan/buildings.shp', 'ft'],
  ];
  for (const [name, relative, unit] of real) {
    const file = path.join(shared, relative);
    result[name] = fs.existsSync(file)
      ? run(out, file, unit)
      : `skipped: ../shared/data/${relative} is absent`;
  }
  for (const count of [10000, 100000]) {
    const { shp, jsonl } = generated(folder, count);
    result[`generated${count}Shapefile`] = run(out, shp);
    result[`generated${count}CityJsonSeq`] = run(out, jsonl);
  }
  return result;
}
