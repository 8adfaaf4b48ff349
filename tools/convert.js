#!/usr/bin/env node
// npm run convert -- --out DIR --var NAME=SOURCE … : simulation output to a Canyon dataset folder.
import { parseArgs } from 'node:util';
import { streamlineOptions } from '../src/shared/flow/streamlineOptions.js';
import { pathToFileURL } from 'node:url';
import { convertDataset } from './convert/convertDataset.js';
import { inspectFiles } from './convert/inspectFiles.js';
import { InputError } from './support/InputError.js';
import { OutputFolder } from './io/OutputFolder.js';
import { WorkerPool } from './support/workerPool.js';
import { printable, printablePath } from './io/printable.js';
import { progressBar } from './support/progressBar.js';
import { FORMATS } from './store/convertStore.js';

export const HELP = `Usage: npm run convert -- --out DIR --var NAME=SOURCE [--var NAME=SOURCE …] [options]

Turns simulation output into a Canyon dataset folder (dataset.json and one atlas PNG per
variable per time step), which the viewer opens.

SOURCE is one of
  'dumps/T_*.txt'        EULAG text dumps, one file per time step (natural order): lines
                         "x y z value", spaces, tabs or commas, E or D exponents, any line
                         order, coordinates as cell centres in metres or as grid indices
  'slices/*/*.png'       Z-slice PNG stacks, one folder per time step (or one folder): grey g
                         stands for LO + g (HI - LO) / 255 of --range NAME=LO:HI, alpha 0 is
                         missing, image row r is voxel row j = r, the first slice at the ground
  FILE:VARIABLE          NetCDF-3 or NetCDF-4 (CF, WRF, PALM, DALES; told by its first bytes,
                         any name), every time step of VARIABLE; 'GLOB:VARIABLE' takes the
                         files of one run (WRF hourly files, PALM restart cycles) in time order
  'run/*.EDX:NAME'       ENVI-met output (EDX header with its EDT body), NAME with or without
                         its units ("Air Temperature")
Quote globs, so the shell leaves them to the converter. --inspect FILE… shows what a file holds
as Canyon reads it, and a convert command for it.

Options
  --out DIR              dataset folder: absent, empty or an earlier Canyon dataset (anything
                         else is refused); replaced only when all of it is written, keeping
                         the files Canyon did not write
  --var NAME=SOURCE      a variable; repeat for several
  --range NAME=LO:HI     value range coded into 1..255 (default: min/max over all frames,
                         ignoring missing values); outside values are clamped and reported
  --wind U,V[,W]         these variables form the wind vector "wind" (rgb8, symmetric range),
                         and its speed sqrt(u² + v² (+ w²)) the scalar "wind_speed", derived
                         from the values (not the codes) over a range of its own
  --no-derived           no wind_speed
  --anomaly NAME[,NAME…] also the level anomaly "NAME_anomaly" of these scalars: each value
                         less the mean of its level's valid cells in that frame, from the
                         values, over a range symmetric about 0; made by default for θ,
                         temperature and humidity read from NetCDF model output (PALM, WRF,
                         DALES, CF), so the street-level structure of a stratified field
                         shows
  --no-anomaly           none by default (those named by --anomaly still are)
  --anomaly-from FRAME   also "NAME_change" beside each anomaly: the value less the same
                         voxel's at frame FRAME (0 is the first)
  --units NAME=UNITS     units of a variable (NetCDF files carry their own)
  --missing VALUE        value marking missing points (default -1e34); anything <= -1e30,
                         NaN or a CF _FillValue / missing_value is missing as well; so
                         are values that are not finite (Inf, 1E+999, or beyond float32's
                         ±3.4e38), which are counted in a warning per frame
  --axis NAME=x|y|z|t    which axis a NetCDF dimension is, for files no convention covers
                         (an ERA "month" axis: --axis month=t); repeat for several
  --dt SECONDS           time between frames (default 30, or the NetCDF time axis)
  --crs EPSG:CODE        coordinate reference system of the grid
  --origin X,Y,Z         south-west-bottom corner of cell (0,0,0) (default: from the source)
  --spacing DX,DY,DZ     cell size in metres (default: from the source)
  --name TEXT            dataset name (default: the folder's name)

Buildings (with the volume, or alone: then added to the dataset in --out, or a new
buildings-only dataset when --out holds none)
  --buildings FILE       SHP (with .shx, .dbf, optional .prj, .cpg), CityGML 1.0/2.0/3.0
                         (.gml), CityJSON 1.0/1.1/2.0 (.json) or CityJSONSeq (.jsonl), a PALM
                         static driver (buildings_3d or buildings_2d), STL (ASCII or binary, in
                         the grid frame); or "mask": blocks from the volume's missing voxels
                         standing on the ground
  --height-field NAME    shapefile field holding the height (default: height, HEIGHT,
                         AVGHT_M, MEANHEIGHT, H, measuredHeight…, else a storeys field)
  --height-unit m|ft     unit of that field (default m; ft for names ending in _ft)
  --storey-height M      metres per storey for a storeys field (default 3)
  --crs EPSG:CODE        also the CRS of buildings that name none
  --mask-buildings       the cells inside the buildings become missing in every frame (for
                         immersed-boundary models such as uDALES, DALES and MicroHH, which
                         store numbers there)
Streamlines (one X3D line set per frame of the wind, coloured by speed, into streamlines/;
with the volume, or alone for the wind already in --out)
  --streamlines          write them
  --seeding KIND         plane (default: a horizontal plane, see --seed-height), grid or random
  --seed-count N         about how many seeds (default 400, at most 100000)
  --seed-height M        height of the seeding plane in metres (default 2, pedestrian level)
  --separation V         least distance between lines in voxels (default 6; Jobard–Lefer;
                         0.1 to 1000)
  --step V               integration step in voxels (default 0.5, RK4; 0.01 to 10)
  --max-length V         longest line each way in voxels (default 600, at most 100000, and
                         at most 100000 steps: --max-length / --step)
  --direction D          forward, backward or both (default both)

  --format png|zarr      png: one atlas PNG per variable per frame (what the viewer opens);
                         zarr: a Zarr v3 store (store.zarr) of the same codes, gzip bricks of
                         64³ with levels of detail, for zarr-python, xarray and HTTP range
                         readers and the viewer's levels of detail, and the PNGs too while
                         the atlas fits in 16384² (streamlines and a second variable read
                         them). Default: png, zarr above 512³ voxels per frame or when the
                         atlas does not fit
  --no-values            no values.zarr: by default each scalar's exact float32 values go
                         beside its 8-bit codes (4 bytes a voxel a frame before gzip, in
                         chunks of whole columns), so the probe, plots and CSV give the
                         file's numbers; leave them out for huge grids, where the readouts
                         then have the codes' precision, (HI - LO) / 254
  --threads N            worker threads (default: one per core)
  --quiet                no progress bar, no summary (warnings and errors still print)
  --inspect FILE…        what Canyon reads in the files (format, dimensions, variables, axes,
                         staggering, time, grid, CRS, fill) and a convert command to start from
  --help                 this text

Example
  npm run convert -- --out public/datasets/run1 --var temperature='run1/T_*.txt' \\
    --var u='run1/U_*.txt' --var v='run1/V_*.txt' --var w='run1/W_*.txt' --wind u,v,w \\
    --units temperature=K --units wind=m/s --crs EPSG:25830 --origin 440000,4474000,0
`;

const OPTIONS = {
  out: { type: 'string' },
  var: { type: 'string', multiple: true, default: [] },
  range: { type: 'string', multiple: true, default: [] },
  wind: { type: 'string' },
  'no-derived': { type: 'boolean', default: false },
  anomaly: { type: 'string', multiple: true, default: [] },
  'no-anomaly': { type: 'boolean', default: false },
  'anomaly-from': { type: 'string' },
  units: { type: 'string', multiple: true, default: [] },
  missing: { type: 'string' },
  dt: { type: 'string' },
  crs: { type: 'string' },
  origin: { type: 'string' },
  spacing: { type: 'string' },
  name: { type: 'string' },
  buildings: { type: 'string' },
  'height-field': { type: 'string' },
  'height-unit': { type: 'string' },
  'storey-height': { type: 'string' },
  'mask-buildings': { type: 'boolean', default: false },
  axis: { type: 'string', multiple: true, default: [] },
  streamlines: { type: 'boolean', default: false },
  seeding: { type: 'string' },
  'seed-count': { type: 'string' },
  'seed-height': { type: 'string' },
  separation: { type: 'string' },
  step: { type: 'string' },
  'max-length': { type: 'string' },
  direction: { type: 'string' },
  threads: { type: 'string' },
  format: { type: 'string' },
  'no-values': { type: 'boolean', default: false },
  quiet: { type: 'boolean', default: false },
  help: { type: 'boolean', default: false },
  inspect: { type: 'boolean', default: false },
};

/** Parses the command line into convertDataset options (throws InputError on bad flags). */
export function parseConvertArguments(argv) {
  let values;
  try {
    ({ values } = parseArgs({
      args: argv,
      options: OPTIONS,
      allowPositionals: false,
      strict: true,
    }));
  } catch (error) {
    throw new InputError(`${error.message}; see --help`);
  }
  if (values.help) return { help: true };
  if (!values.out) throw new InputError('--out DIR is required; see --help');
  const pairs = (flag, list) =>
    list.map((item) => {
      const at = item.indexOf('=');
      if (at <= 0) throw new InputError(`--${flag} ${item}: expected NAME=VALUE`);
      return [item.slice(0, at), item.slice(at + 1)];
    });
  const ranges = {};
  for (const [name, text] of pairs('range', values.range)) {
    const match = /^\s*([-+]?[\d.]+(?:e[-+]?\d+)?)\s*:\s*([-+]?[\d.]+(?:e[-+]?\d+)?)\s*$/i.exec(
      text,
    );
    const range = match && [Number(match[1]), Number(match[2])];
    if (!range || !range.every(Number.isFinite) || !(range[0] < range[1])) {
      throw new InputError(
        `--range ${name}=${text}: expected LO:HI with LO < HI, e.g. ${name}=298:313`,
      );
    }
    ranges[name] = range;
  }
  return {
    out: values.out,
    variables: pairs('var', values.var).map(([name, source]) => ({ name, source })),
    ranges,
    units: Object.fromEntries(pairs('units', values.units)),
    wind: values.wind ? values.wind.split(',').map((name) => name.trim()) : [],
    derived: !values['no-derived'],
    anomaly: !values['no-anomaly'],
    anomalyNames: anomalyNames(values.anomaly),
    anomalyFrom:
      values['anomaly-from'] === undefined
        ? undefined
        : number('anomaly-from', values['anomaly-from'], (v) => Number.isInteger(v) && v >= 0),
    missing: values.missing === undefined ? undefined : number('missing', values.missing),
    dt: values.dt === undefined ? undefined : number('dt', values.dt, (v) => v > 0),
    crs: values.crs === undefined ? undefined : crs(values.crs),
    origin: values.origin === undefined ? undefined : vector('origin', values.origin, () => true),
    spacing:
      values.spacing === undefined ? undefined : vector('spacing', values.spacing, (v) => v > 0),
    name: values.name,
    buildings: values.buildings,
    heightField: values['height-field'],
    heightUnit: values['height-unit'] === undefined ? undefined : heightUnit(values['height-unit']),
    storeyHeight:
      values['storey-height'] === undefined
        ? undefined
        : number('storey-height', values['storey-height'], (v) => v > 0),
    maskBuildings: maskBuildings(values),
    axes: axisFlags(pairs('axis', values.axis)),
    streamlines: values.streamlines ? streamlineFlags(values) : null,
    threads:
      values.threads === undefined
        ? undefined
        : number('threads', values.threads, (v) => Number.isInteger(v) && v > 0),
    format: values.format === undefined ? undefined : format(values.format),
    values: !values['no-values'],
    quiet: values.quiet,
  };
}

function number(flag, text, valid = () => true) {
  const value = Number(text);
  if (text.trim() === '' || !Number.isFinite(value) || !valid(value))
    throw new InputError(`--${flag} ${text}: not a valid number here`);
  return value;
}

function vector(flag, text, valid) {
  const parts = text.split(',').map(Number);
  if (parts.length !== 3 || !parts.every((v) => Number.isFinite(v) && valid(v))) {
    throw new InputError(`--${flag} ${text}: expected three numbers X,Y,Z`);
  }
  return parts;
}

/** --anomaly NAME[,NAME…] (repeatable): the names, each once. */
function anomalyNames(list) {
  const names = list.flatMap((item) => item.split(',').map((name) => name.trim()));
  if (names.some((name) => name === ''))
    throw new InputError(`--anomaly ${list.join(',')}: expected NAME[,NAME…], no empty name`);
  return [...new Set(names)];
}

/** --axis NAME=x|y|z|t: which axis a NetCDF dimension is, where no convention says. */
function axisFlags(pairs) {
  const axes = {};
  for (const [dimension, axis] of pairs) {
    if (!['x', 'y', 'z', 't'].includes(axis))
      throw new InputError(`--axis ${dimension}=${axis}: the axis is x, y, z or t`);
    axes[dimension] = axis;
  }
  return axes;
}

/** --mask-buildings needs a volume and buildings from a file (not from the volume's own mask). */
function maskBuildings(values) {
  if (!values['mask-buildings']) return false;
  if (values.var.length === 0 || !values.buildings || values.buildings === 'mask')
    throw new InputError(
      '--mask-buildings: give the volume (--var) and its buildings from a file (--buildings FILE)',
    );
  return true;
}

function format(text) {
  if (!FORMATS.includes(text))
    throw new InputError(`--format ${text}: expected ${FORMATS.join(' or ')}`);
  return text;
}

function heightUnit(text) {
  if (text !== 'm' && text !== 'ft')
    throw new InputError(`--height-unit ${text}: expected m or ft`);
  return text;
}

function crs(text) {
  if (!/^EPSG:\d+$/i.test(text))
    throw new InputError(`--crs ${text}: expected EPSG:CODE, e.g. EPSG:25830`);
  return text.toUpperCase();
}

/** How long a signal's handler waits for the workers to stop before it removes their folder. */
const STOP_WORKERS_MS = 1000;

let signalsHandled = false;

/**
 * Ctrl-C, SIGTERM and SIGHUP: no folder is committed any more, the workers stop (none may write
 * into a folder being removed), every partial folder goes with its lock, and the process exits
 * with the signal's status (128 + its number). A second signal meanwhile changes nothing.
 */
function handleSignals() {
  if (signalsHandled) return;
  signalsHandled = true;
  const signals = { SIGINT: 130, SIGTERM: 143, SIGHUP: 129 };
  let handling = false;
  for (const [signal, code] of Object.entries(signals)) {
    process.on(signal, () => {
      if (handling) return;
      handling = true;
      OutputFolder.interrupt();
      const waited = new Promise((resolve) => setTimeout(resolve, STOP_WORKERS_MS));
      Promise.race([WorkerPool.closeAll(), waited]).finally(() => {
        let left = '';
        try {
          OutputFolder.discardAllSync();
        } catch (error) {
          left = `; could not remove ${printablePath(error.path ?? 'everything')} (${error.code ?? error.message})`;
        }
        process.stderr.write(`\ninterrupted: nothing was written (${signal})${left}\n`);
        process.exit(code);
      });
    });
  }
}

export async function main(argv) {
  // a partial folder never outlives an interrupted run; the dataset already there stays intact
  handleSignals();
  try {
    // --inspect FILE…: what Canyon reads in the files, and a command to convert them
    if (argv.includes('--inspect')) {
      process.stdout.write(await inspectFiles(argv.filter((arg) => arg !== '--inspect')));
      return 0;
    }
    const options = parseConvertArguments(argv);
    if (options.help) {
      process.stdout.write(HELP);
      return 0;
    }
    const bar = progressBar(process.stderr, { enabled: process.stderr.isTTY && !options.quiet });
    // (control characters a name brought into a line are shown escaped, never sent raw)
    const say = (line) => {
      if (options.quiet) return;
      bar.done();
      process.stdout.write(`${printable(line, Infinity)}\n`);
    };
    const started = performance.now();
    const dataset = await convertDataset(options, {
      progress: bar.update,
      log: say,
      warn: (line) => {
        bar.done();
        process.stderr.write(`${printable(line, Infinity)}\n`);
      },
    });
    bar.done();
    const seconds = (performance.now() - started) / 1000;
    const parts = [...Object.keys(dataset.variables), ...(dataset.buildings ? ['buildings'] : [])];
    const frames = dataset.times.length > 0 ? `, ${dataset.times.length} frame(s)` : '';
    say(
      `wrote ${printablePath(options.out)}: ${parts.join(', ')}${frames} in ${seconds.toFixed(1)} s`,
    );
    return 0;
  } catch (error) {
    // a signal is being handled: its handler ends the process
    if (error.name === 'Interrupted') return new Promise(() => {});
    if (error.name === 'InputError') {
      process.stderr.write(`error: ${printable(error.message, Infinity)}\n`);
      return 1;
    }
    process.stderr.write(`error: ${error.stack ?? error.message}\n`);
    return 1;
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = await main(process.argv.slice(2));
}

/** The --streamlines options, checked (an InputError names the flag). */
function streamlineFlags(values) {
  const flags = {
    seeding: 'seeding',
    'seed-count': 'count',
    'seed-height': 'height',
    separation: 'separation',
    step: 'step',
    'max-length': 'maxLength',
    direction: 'direction',
  };
  const given = {};
  for (const [flag, name] of Object.entries(flags)) {
    if (values[flag] === undefined) continue;
    given[name] = ['seeding', 'direction'].includes(name) ? values[flag] : Number(values[flag]);
  }
  try {
    return streamlineOptions(given);
  } catch (error) {
    const name = /^streamlines: (\w+)/.exec(error.message)?.[1];
    const flag = Object.entries(flags).find(([, option]) => option === name)?.[0] ?? 'streamlines';
    throw new InputError(`--${flag}: ${error.message.replace(/^streamlines: /, '')}`);
  }
}
