// The probe's plots and exports in the viewer, on a small converted dataset given a start time,
// a CRS and uneven layers: two probes (one pinned) go out as one long CSV table whose values are
// the file's own (values.zarr; without it, the decoded codes to the printed precision), and as a
// CF NetCDF-3 file the
// project's reader reads back with the right dimensions, coordinates and values (and pandas and
// xarray, when the Python has them); the profile has height upright and the time series' axis
// gives the dates in UTC whatever the browser's time zone. Without a start time, seconds.
// (The probe's click itself is probe.test.js's: here the plots are handed the probed voxels.)
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browserSkip, launchBrowser } from '../helpers/browser.js';
import { startVite } from '../helpers/viteServer.js';
import { openViewer } from '../helpers/viewerPage.js';
import { REPOSITORY } from '../helpers/sharedData.js';
import { smallDatasetVariants } from '../helpers/smallDataset.js';
import { readWithPython } from '../helpers/probeFiles.js';
import { netcdfHeader } from '../helpers/netcdfHeader.js';
import { readDatasetJson, readFrameCodes } from '../../tools/io/datasetReader.js';
import { openNetcdf3 } from '../../tools/formats/netcdf/netcdf3File.js';
import { decodeValue } from '../../src/shared/valueEncoding.js';
import { codeQuantum, decimalsFor, formatMeasured } from '../../src/shared/valueFormat.js';

// under public/datasets (git-ignored), so that the dev server serves them from the page's origin
const folder = path.join(REPOSITORY, `public/datasets/.probeExports-${process.pid}`);
const output = path.join(REPOSITORY, 'test/output/probeExports');
const START = '2019-03-06T10:00:00.000Z';
const LEVELS = [1, 3.5, 8];
const VOXELS = [
  [2, 3, 1],
  [5, 1, 2],
];
const FRAMES = 3;

/** The small dataset as `dated` (start time, CRS, uneven layers, units) and as converted. */
function writeDatasets() {
  fs.mkdirSync(folder, { recursive: true });
  process.on('exit', () => fs.rmSync(folder, { recursive: true, force: true }));
  const variant = smallDatasetVariants(folder, FRAMES);
  variant('dated', (dataset) => {
    dataset.startTime = START;
    Object.assign(dataset.grid, { levels: LEVELS, origin: [440000, 4474000, 650] });
    dataset.grid.crs = 'EPSG:25830';
    Object.assign(dataset.variables.temperature, { units: 'K', longName: 'air temperature' });
  });
  // the same without its exact values: the codes decoded
  variant('coded', (dataset) => {
    dataset.startTime = START;
    Object.assign(dataset.grid, { levels: LEVELS, origin: [440000, 4474000, 650] });
    dataset.grid.crs = 'EPSG:25830';
    Object.assign(dataset.variables.temperature, { units: 'K', longName: 'air temperature' });
    delete dataset.values;
    delete dataset.variables.temperature.values;
  });
  return path.join(folder, 'dated');
}

/** The dumps' value at voxel (i, j, k) of frame f (smallDataset.js), as float32. */
const exactAt = (i, j, k, f) => Math.fround(300 + ((i + 8 * (j + 6 * k)) % 11) * 0.5 + f);

/** Checks the CSV's rows against `valueText(i, j, k, frame)`. */
function checkCsv(csv, dataset, valueText) {
  const [header, ...rows] = csv.trim().split('\n');
  assert.equal(header, 'probe,series,time,date,x,y,z,variable,value,units');
  assert.equal(rows.length, VOXELS.length * (FRAMES + LEVELS.length));
  for (const row of rows) {
    const fields = row.split(',');
    assert.equal(fields.length, 10, row);
    const [probe, series, time, date, x, y, z, variable, value, units] = fields;
    const [i, j, k] = VOXELS[probe - 1];
    const frame = series === 'time' ? dataset.times.indexOf(Number(time)) : 1;
    const layer = series === 'time' ? k : LEVELS.indexOf(Number(z));
    assert.ok(frame >= 0 && layer >= 0, row);
    assert.equal(
      date,
      new Date(Date.parse(START) + 1000 * Number(time)).toISOString().replace('.000', ''),
    );
    assert.deepEqual([Number(x), Number(y), Number(z)], [4 * i + 2, 4 * j + 2, LEVELS[layer]]);
    assert.deepEqual([variable, units], ['temperature', 'K']);
    assert.equal(value, valueText(i, j, layer, frame), row);
  }
}

/** In the page: each voxel probed (the first pinned), then the exports and the charts' facts. */
async function probeAndExport(page, voxels) {
  return page.evaluate(async (voxels) => {
    const { plots } = window.canyonViewer;
    for (const [n, voxel] of voxels.entries()) {
      await plots.show({ kind: 'volume', voxel, position: voxel.map((v) => 4 * v + 2) });
      if (n < voxels.length - 1) plots.pin();
    }
    const [series, profile] = plots.charts;
    return {
      csv: plots.csv(),
      netcdf: Array.from(plots.netcdf()),
      profile: {
        scales: { x: [profile.scales.x.ori, profile.scales.x.dir], y: profile.scales.y.ori },
        axes: profile.axes.map((axis) => [axis.side, axis.label]),
        // canvas pixels from the top: the lowest layer lies lowest
        bottomToTop: profile.data[0].map((height) => profile.valToPos(height, 'x')),
        title: document.querySelector('#plot-profile .u-title').textContent,
      },
      series: {
        time: series.scales.x.time,
        label: series.axes[0].label,
        ticks: series.axes[0]._values,
        title: document.querySelector('#plot-time .u-title').textContent,
      },
    };
  }, voxels);
}

test(
  "the probe's CSV and NetCDF, and its charts' axes",
  { skip: browserSkip, timeout: 240000 },
  async (t) => {
    const dated = writeDatasets();
    const dataset = readDatasetJson(dated);
    const [nx, ny] = dataset.grid.dimensions;
    const { range } = dataset.variables.temperature;
    const decimals = decimalsFor(codeQuantum(range));
    const codes = Array.from({ length: FRAMES }, (_, f) =>
      readFrameCodes(dated, dataset, 'temperature', f),
    );
    const valueAt = (i, j, k, f) => decodeValue(codes[f][i + nx * (j + ny * k)], range);
    fs.mkdirSync(output, { recursive: true });
    const vite = await startVite();
    const browser = await launchBrowser();
    const open = async (name) => {
      const address = `${vite.origin}/?dataset=datasets/${path.basename(folder)}/${name}/&t=1`;
      const { page, errors } = await openViewer(browser, address);
      // far from UTC: the charts must not show the browser's clock
      await page.emulateTimezone('America/New_York');
      return { page, errors };
    };
    try {
      const { page, errors } = await open('dated');
      const shown = await probeAndExport(page, VOXELS);
      const csvFile = path.join(output, 'probes.csv');
      const ncFile = path.join(output, 'probes.nc');
      fs.writeFileSync(csvFile, shown.csv);
      fs.writeFileSync(ncFile, Uint8Array.from(shown.netcdf));

      await t.test("the CSV is one table of the voxels' exact values", () =>
        checkCsv(shown.csv, dataset, (i, j, k, f) => formatMeasured(exactAt(i, j, k, f))),
      );

      await t.test('the NetCDF reads back with its dimensions, coordinates and values', () => {
        const netcdf = openNetcdf3(ncFile);
        const header = netcdfHeader(ncFile);
        try {
          assert.deepEqual(Object.fromEntries(netcdf.dimensions), { probe: 2, time: 3, z: 3 });
          assert.equal(netcdf.attributes.Conventions, 'CF-1.8', header);
          const time = netcdf.variables.get('time');
          assert.equal(time.attributes.units, 'seconds since 2019-03-06T10:00:00Z');
          assert.deepEqual(Array.from(netcdf.read('time')), dataset.times);
          assert.deepEqual(Array.from(netcdf.read('z')), LEVELS);
          assert.equal(netcdf.variables.get('z').attributes.positive, 'up');
          assert.deepEqual(Array.from(netcdf.read('probe_x')), [10, 22]);
          assert.deepEqual(Array.from(netcdf.read('probe_y')), [14, 6]);
          assert.deepEqual(Array.from(netcdf.read('probe_z')), [3.5, 8]);
          assert.deepEqual(Array.from(netcdf.read('probe_easting')), [440010, 440022]);
          assert.equal(netcdf.variables.get('probe_easting').attributes.crs, 'EPSG:25830');
          assert.deepEqual(Array.from(netcdf.read('profile_time')), [dataset.times[1]]);
          assert.equal(netcdf.variables.get('temperature').attributes.units, 'K');
          const series = VOXELS.flatMap(([i, j, k]) =>
            dataset.times.map((_, f) => exactAt(i, j, k, f)),
          );
          assert.deepEqual(Array.from(netcdf.read('temperature')), series);
          const profiles = VOXELS.flatMap(([i, j]) => LEVELS.map((_, k) => exactAt(i, j, k, 1)));
          assert.deepEqual(Array.from(netcdf.read('temperature_profile')), profiles);
        } finally {
          netcdf.close();
        }
      });

      await t.test('the profile has height upright, the time axis dates in UTC', () => {
        assert.deepEqual(shown.profile.scales, { x: [1, 1], y: 0 });
        assert.deepEqual(shown.profile.axes, [
          [3, 'height (m)'],
          [2, 'temperature (K)'],
        ]);
        const pixels = shown.profile.bottomToTop;
        assert.ok(pixels[0] > pixels[1] && pixels[1] > pixels[2], `${pixels}`);
        assert.match(shown.profile.title, /against height \(m\), 2019-03-06 10:00:30 UTC/);
        assert.equal(shown.series.time, true);
        assert.equal(shown.series.label, 'time (UTC)');
        // 10:00 UTC is 05:00 in New York: the ticks say 10:00…
        assert.ok(shown.series.ticks.length >= 2, `${shown.series.ticks}`);
        shown.series.ticks.forEach((tick) => assert.match(tick, /^10:0[01]/, tick));
        assert.match(shown.series.ticks[0], /\n2019-03-06$/);
      });

      await t.test('pandas and xarray read the files as they are', (t) => {
        const { skip, read } = readWithPython(csvFile, ncFile);
        if (skip) return t.skip(skip);
        assert.equal(read.rows, VOXELS.length * (FRAMES + LEVELS.length));
        assert.equal(read.valueKind, 'f');
        assert.deepEqual(read.dims, { probe: 2, time: 3, z: 3 });
        assert.deepEqual(
          read.time.map((date) => date.slice(0, 19)),
          ['2019-03-06T10:00:00', '2019-03-06T10:00:30', '2019-03-06T10:01:00'],
        );
      });
      assert.deepEqual(errors, []);
      await page.close();

      await t.test('without exact values: the codes decoded, to their step', async () => {
        const { page, errors } = await open('coded');
        const coded = await probeAndExport(page, VOXELS);
        checkCsv(coded.csv, dataset, (i, j, k, f) => valueAt(i, j, k, f).toFixed(decimals));
        assert.deepEqual(errors, []);
        await page.close();
      });

      await t.test('without a start time: seconds, and no date column', async () => {
        const { page, errors } = await open('good');
        const plain = await probeAndExport(page, VOXELS.slice(0, 1));
        assert.equal(plain.csv.split('\n')[0], 'probe,series,time,x,y,z,variable,value,units');
        assert.equal(plain.series.time, false);
        assert.equal(plain.series.label, 'time (s)');
        assert.deepEqual(errors, []);
        await page.close();
      });
    } finally {
      await browser.close();
      await vite.close();
    }
  },
);
