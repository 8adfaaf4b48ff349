#!/usr/bin/env node
// npm run sample: writes the synthetic sample district (a shapefile of about 40 buildings and 12
// frames of temperature and wind as EULAG-style text dumps, 250×250×25 cells of 4 m) and converts
// it with the same converter a user runs.
import fs from 'node:fs';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { pathToFileURL } from 'node:url';
import { generateDistrict } from './sample/district.js';
import { writePolygonShapefile } from './fixtures/shapefileWriter.js';
import { WorkerPool } from './support/workerPool.js';
import { streamlineOptions } from '../src/shared/flow/streamlineOptions.js';
import { convertDataset } from './convert/convertDataset.js';
import { progressBar } from './support/progressBar.js';
import { FIGURE2_FOLDER, writeFigure2Files } from './sample/figure2.js';
import { readDatasetJson } from './io/datasetReader.js';

export const SAMPLE_DATASET = 'public/datasets/sample';
export const SAMPLE_GRID = { dimensions: [250, 250, 25], spacing: [4, 4, 4] };
const ORIGIN = [440000, 4474000, 0];
const CRS = 'EPSG:25830';
const SEED = 20121;
const SECONDS_PER_FRAME = 30;
const ETRS89_UTM30N_WKT =
  'PROJCS["ETRS_1989_UTM_Zone_30N",GEOGCS["GCS_ETRS_1989",DATUM["D_ETRS_1989",' +
  'SPHEROID["GRS_1980",6378137.0,298.257222101]],PRIMEM["Greenwich",0.0],' +
  'UNIT["Degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],' +
  'PARAMETER["False_Easting",500000.0],PARAMETER["False_Northing",0.0],' +
  'PARAMETER["Central_Meridian",-3.0],PARAMETER["Scale_Factor",0.9996],' +
  'PARAMETER["Latitude_Of_Origin",0.0],UNIT["Meter",1.0]]';

/**
 * The variables a current sample has: one made before wind_speed was derived is remade, and so
 * is one without values.zarr.
 */
export const SAMPLE_VARIABLES = ['temperature', 'wind', 'wind_speed'];

/**
 * Why the sample in `folder` must be made (again): a sentence, or null when it is there with
 * every variable of SAMPLE_VARIABLES (npm start makes it then, once).
 */
export function sampleNeedsMaking(folder = SAMPLE_DATASET) {
  if (!fs.existsSync(path.join(folder, 'dataset.json'))) return 'The sample dataset is missing';
  let dataset;
  try {
    dataset = readDatasetJson(folder);
  } catch (error) {
    return `The sample dataset cannot be read (${error.message})`;
  }
  const lacking = SAMPLE_VARIABLES.filter((name) => !dataset.variables?.[name]);
  if (lacking.length > 0)
    return `The sample dataset predates ${lacking.join(', ')} (an older Canyon made it)`;
  return dataset.values ? null : 'The sample dataset predates its exact values (values.zarr)';
}

const HELP = `Usage: npm run sample -- [--out DIR] [--work DIR] [--frames N] [--keep-dumps] [--quiet]

Writes the synthetic sample district and converts it:
  WORK/buildings.shp (.shx .dbf .prj .cpg)  ${'~'}40 footprints in ${CRS}, field "height" in metres
  WORK/dumps/{temperature,u,v,w}_NNN.txt    EULAG-style dumps "x y z value", -1e34 in buildings
  OUT/                                      the dataset (npm run convert with --wind u,v,w
                                            and --buildings WORK/buildings.shp)

  --out DIR      dataset folder (default ${SAMPLE_DATASET})
  --work DIR     folder for the generated input (default sample)
  --frames N     time steps, ${SECONDS_PER_FRAME} s apart (default 12)
  --keep-dumps   keep the text dumps (about 1.6 GB for 12 frames) after converting
  --quiet        print nothing but errors
`;

/** Writes the sample input and converts it; returns the dataset.json written. */
export async function makeSample({
  out = SAMPLE_DATASET,
  work = 'sample',
  frames = 12,
  keepDumps = false,
  quiet = false,
} = {}) {
  const say = quiet ? () => {} : (line) => process.stdout.write(`${line}\n`);
  const dumps = path.join(work, 'dumps');
  fs.mkdirSync(dumps, { recursive: true });
  const buildings = writeSampleBuildings(work);
  say(`wrote ${path.join(work, 'buildings.shp')}: ${buildings} buildings`);
  const seconds = await writeSampleDumps(dumps, frames, quiet);
  say(`wrote ${frames} frames of temperature, u, v, w to ${dumps}/ in ${seconds.toFixed(1)} s`);
  const dataset = await convertSample(out, work, dumps, { quiet, say });
  if (!keepDumps) fs.rmSync(dumps, { recursive: true, force: true });
  if (path.resolve(out) === path.resolve(SAMPLE_DATASET)) writeFigure2Files(out, FIGURE2_FOLDER);
  say(`wrote ${out}${keepDumps ? '' : ` (removed the dumps; --keep-dumps keeps them)`}`);
  return dataset;
}

/** The district's buildings as WORK/buildings.shp (with its .shx, .dbf, .prj, .cpg): how many. */
function writeSampleBuildings(work) {
  const grid = SAMPLE_GRID;
  const size = grid.dimensions.map((n, a) => n * grid.spacing[a]);
  const buildings = generateDistrict({ size, seed: SEED });
  const records = buildings.map((building) => ({
    rings: building.parts
      .flat()
      .map((ring) => ring.map(([x, y]) => [ORIGIN[0] + x, ORIGIN[1] + y])),
    properties: {
      id: building.id,
      name: building.name,
      height: building.height,
      storeys: building.storeys,
    },
  }));
  const fields = [
    { name: 'id', type: 'N', length: 6 },
    { name: 'name', type: 'C', length: 24 },
    { name: 'height', type: 'N', length: 7, decimals: 1 },
    { name: 'storeys', type: 'N', length: 3 },
  ];
  writePolygonShapefile(path.join(work, 'buildings'), records, fields, ETRS89_UTM30N_WKT);
  return buildings.length;
}

/** The frames' text dumps, written by two workers, with a progress bar: the seconds taken. */
async function writeSampleDumps(dumps, frames, quiet) {
  const grid = SAMPLE_GRID;
  const bar = progressBar(process.stderr, { enabled: process.stderr.isTTY && !quiet });
  const pool = new WorkerPool(
    new URL('./sample/sampleWorker.js', import.meta.url),
    Math.min(frames, 2),
  );
  let done = 0;
  const started = performance.now();
  try {
    await Promise.all(
      Array.from({ length: frames }, (_, frame) =>
        pool
          .run({ grid, seed: SEED, frame, seconds: frame * SECONDS_PER_FRAME, folder: dumps })
          .then(() =>
            bar.update({
              phase: 'sample',
              done: ++done,
              total: frames,
              bytes: 0,
              seconds: (performance.now() - started) / 1000,
            }),
          ),
      ),
    );
  } finally {
    bar.done();
    await pool.close();
  }
  return (performance.now() - started) / 1000;
}

/** Converts the dumps and the buildings into the dataset `out`, as npm run convert would. */
async function convertSample(out, work, dumps, { quiet, say }) {
  const convertBar = progressBar(process.stderr, { enabled: process.stderr.isTTY && !quiet });
  const dataset = await convertDataset(
    {
      out,
      name: 'Canyon sample district (synthetic)',
      variables: ['temperature', 'u', 'v', 'w'].map((name) => ({
        name,
        source: `${dumps}/${name}_*.txt`,
      })),
      wind: ['u', 'v', 'w'],
      units: { temperature: 'K', wind: 'm/s' },
      crs: CRS,
      origin: ORIGIN,
      dt: SECONDS_PER_FRAME,
      buildings: path.join(work, 'buildings.shp'),
      // the offline line sets too (streamlines/NNN.x3d), as pages that inline lines use them
      streamlines: streamlineOptions({ count: 150, maxLines: 150, separation: 8, maxLength: 300 }),
    },
    {
      progress: convertBar.update,
      log: (line) => {
        convertBar.done();
        say(line);
      },
      warn: (line) => process.stderr.write(`${line}\n`),
    },
  );
  convertBar.done();
  return dataset;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  try {
    const { values } = parseArgs({
      options: {
        out: { type: 'string' },
        work: { type: 'string' },
        frames: { type: 'string' },
        'keep-dumps': { type: 'boolean' },
        quiet: { type: 'boolean' },
        help: { type: 'boolean' },
      },
    });
    if (values.help) process.stdout.write(HELP);
    else {
      const frames = values.frames === undefined ? 12 : Number(values.frames);
      if (!Number.isInteger(frames) || frames < 1)
        throw new Error(`--frames ${values.frames}: expected a whole number >= 1`);
      await makeSample({
        out: values.out,
        work: values.work,
        frames,
        keepDumps: values['keep-dumps'],
        quiet: values.quiet,
      });
    }
  } catch (error) {
    process.stderr.write(
      `error: ${error.name === 'InputError' || error.code?.startsWith('ERR_PARSE_ARGS') ? error.message : error.stack}\n`,
    );
    process.exitCode = 1;
  }
}
