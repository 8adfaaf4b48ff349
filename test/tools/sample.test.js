import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as shapefile from 'shapefile';
import { makeSample, SAMPLE_GRID, sampleNeedsMaking } from '../../tools/sample.js';
import { generateDistrict, rasterizeDistrict } from '../../tools/sample/district.js';
import { readDatasetJson, readFrameCodes } from '../../tools/io/datasetReader.js';
import { decodeValue } from '../../src/shared/valueEncoding.js';
import { temporaryFolder } from '../helpers/temporary.js';
import { readBuildingsX3d } from '../helpers/x3dBuildings.js';

const folder = temporaryFolder();
const out = path.join(folder, 'dataset');
const work = path.join(folder, 'work');
const [nx, ny] = SAMPLE_GRID.dimensions;

test('the sample district: a shapefile, dumps converted by the converter, plausible fields', async (t) => {
  await makeSample({ out, work, frames: 2, quiet: true });
  const dataset = readDatasetJson(out);

  await t.test('the dataset follows the contract', () => {
    assert.deepEqual(dataset.grid, {
      dimensions: [250, 250, 25],
      spacing: [4, 4, 4],
      origin: [440000, 4474000, 0],
      crs: 'EPSG:25830',
    });
    assert.deepEqual(dataset.times, [0, 30]);
    assert.equal(dataset.variables.temperature.units, 'K');
    assert.deepEqual(dataset.variables.wind.components, ['u', 'v', 'w']);
    assert.equal(
      fs.existsSync(path.join(work, 'dumps')),
      false,
      'the dumps are removed after converting',
    );
  });

  await t.test('the buildings are in the dataset, in the grid frame, one per footprint', () => {
    assert.equal(dataset.buildings, 'buildings.x3d');
    const { ids, heights } = readBuildingsX3d(path.join(out, 'buildings.x3d'));
    const district = generateDistrict({ size: [1000, 1000, 100], seed: 20121 });
    assert.equal(ids.size, district.length);
    for (const building of district)
      assert.equal(heights.get(String(building.id)), building.height);
    const [x0, y0, z0, x1, y1] = dataset.buildingsExtent;
    assert.ok(x0 > 0 && y0 > 0 && z0 === 0 && x1 < 1000 && y1 < 1000);
  });

  await t.test('about 40 buildings with heights, in the grid CRS', async () => {
    const collection = await shapefile.read(
      path.join(work, 'buildings.shp'),
      path.join(work, 'buildings.dbf'),
    );
    assert.ok(
      collection.features.length >= 35 && collection.features.length <= 45,
      `${collection.features.length}`,
    );
    for (const feature of collection.features) {
      assert.ok(
        feature.properties.height >= 8 && feature.properties.height <= 84,
        `${feature.properties.height}`,
      );
      const [x, y] =
        feature.geometry.type === 'Polygon'
          ? feature.geometry.coordinates[0][0]
          : feature.geometry.coordinates[0][0][0];
      assert.ok(x > 440000 && x < 441000 && y > 4474000 && y < 4475000);
    }
    assert.ok(
      collection.features.some(
        (f) => f.geometry.type === 'Polygon' && f.geometry.coordinates.length > 1,
      ),
      'a courtyard',
    );
    assert.ok(
      collection.features.some((f) => f.geometry.type === 'MultiPolygon'),
      'a multi-part building',
    );
  });

  const size = SAMPLE_GRID.dimensions.map((n, a) => n * SAMPLE_GRID.spacing[a]);
  const { mask } = rasterizeDistrict(generateDistrict({ size, seed: 20121 }), SAMPLE_GRID);
  const temperature = [0, 1].map((frame) => readFrameCodes(out, dataset, 'temperature', frame));
  const wind = readFrameCodes(out, dataset, 'wind', 0);

  await t.test('missing voxels are exactly the buildings', () => {
    for (let n = 0; n < mask.length; n++) {
      assert.equal(temperature[0][n] === 0, mask[n] === 1, `voxel ${n}`);
      assert.equal(wind[3 * n] === 0, mask[n] === 1);
    }
  });

  await t.test(
    'the surface layer is warm, the wind grows with height from the west-south-west',
    () => {
      const range = dataset.variables.temperature.range;
      const mean = (codes, k, decode) => {
        let sum = 0;
        let count = 0;
        for (let n = nx * ny * k; n < nx * ny * (k + 1); n++)
          if (codes[n]) ((sum += decode(codes[n])), count++);
        return sum / count;
      };
      assert.ok(
        mean(temperature[0], 0, (c) => decodeValue(c, range)) >
          mean(temperature[0], 20, (c) => decodeValue(c, range)) + 1,
      );
      const windRange = dataset.variables.wind.range;
      const component = (c, k) => {
        let sum = 0;
        let count = 0;
        for (let n = nx * ny * k; n < nx * ny * (k + 1); n++)
          if (wind[3 * n]) ((sum += decodeValue(wind[3 * n + c], windRange)), count++);
        return sum / count;
      };
      const [uTop, vTop, uGround] = [component(0, 24), component(1, 24), component(0, 0)];
      assert.ok(uTop > 3 && vTop > 0.5, `top wind ${uTop}, ${vTop}`);
      assert.ok(uGround < uTop / 2, `ground ${uGround} vs top ${uTop}`);
      assert.ok(Math.abs(component(2, 12)) < 0.5, 'no mean vertical wind');
    },
  );

  await t.test('wind_speed is derived from the wind, missing in the buildings', () => {
    const speed = dataset.variables.wind_speed;
    assert.deepEqual(speed.derivedFrom, { vector: 'wind', quantity: 'speed' });
    assert.equal(speed.units, 'm/s');
    assert.ok(speed.range[0] >= 0 && speed.range[1] > 3, `${speed.range}`);
    const codes = readFrameCodes(out, dataset, 'wind_speed', 0);
    for (let n = 0; n < mask.length; n++) assert.equal(codes[n] === 0, mask[n] === 1);
    // |v| is at least each decoded component's size, within the codes' steps
    const windRange = dataset.variables.wind.range;
    const step = (windRange[1] - windRange[0]) / 254 + (speed.range[1] - speed.range[0]) / 254;
    for (let n = 0; n < mask.length; n += 997)
      if (codes[n])
        assert.ok(
          decodeValue(codes[n], speed.range) + step >=
            Math.abs(decodeValue(wind[3 * n], windRange)),
          `voxel ${n}`,
        );
  });

  await t.test('npm start remakes a sample made before wind_speed, not a current one', () => {
    assert.equal(sampleNeedsMaking(out), null);
    const old = path.join(folder, 'old');
    fs.mkdirSync(old);
    const before = structuredClone(dataset);
    delete before.variables.wind_speed;
    fs.writeFileSync(path.join(old, 'dataset.json'), JSON.stringify(before));
    assert.match(sampleNeedsMaking(old), /predates wind_speed/);
    assert.match(sampleNeedsMaking(path.join(folder, 'nowhere')), /is missing/);
  });

  await t.test('the heat island drifts between frames', () => {
    let changed = 0;
    for (let n = 0; n < nx * ny * 3; n++) if (temperature[0][n] !== temperature[1][n]) changed++;
    assert.ok(changed > nx * ny, `${changed} voxels changed`);
  });
});
