// --inspect and PALM's static driver: inspected itself it is reported as the model's input it is
// (terrain, buildings, surface types; never variables to convert), with how to use it; beside a
// PALM output file on the same columns it becomes that output's --buildings. PALM names its driver
// RUN_static, without an extension, so drivers are found by their contents, not their names.
import fs from 'node:fs';
import path from 'node:path';
import { openNetcdf } from '../formats/netcdf/netcdfFile.js';
import {
  horizontalGrid,
  isPalmOutput,
  isStaticDriver,
  readStaticDriver,
  sameColumns,
} from './palmStaticDriver.js';
import { reportCoordinate, reportNumber } from './reportNumber.js';
import { shellWord } from './shellWord.js';

/** At most this many NetCDF files of a folder are opened to look for drivers and outputs. */
const MAX_NEIGHBOURS = 64;
const NETCDF_SIGNATURES = ['CDF\u0001', 'CDF\u0002', 'CDF\u0005', '\u0089HDF'];

/**
 * The PALM static drivers and PALM output files in the folder of `file` (not itself), each with
 * its columns; files named *static* are looked at first. Unreadable files are passed over.
 * @param {Map<string, object[]>} [cache] per folder, for several files of one folder
 * @returns {Promise<{ file: string, kind: 'driver'|'output', grid: object|null }[]>}
 */
export async function palmFilesBeside(file, cache = new Map()) {
  const folder = path.dirname(file);
  if (!cache.has(folder)) cache.set(folder, await palmFilesIn(folder));
  const self = path.resolve(file);
  return cache.get(folder).filter((entry) => path.resolve(entry.file) !== self);
}

async function palmFilesIn(folder) {
  let names;
  try {
    names = fs.readdirSync(folder).sort();
  } catch {
    return [];
  }
  names.sort((a, b) => Number(/static/i.test(b)) - Number(/static/i.test(a)));
  const found = [];
  let opened = 0;
  for (const name of names) {
    const file = path.join(folder, name);
    if (opened >= MAX_NEIGHBOURS || !looksLikeNetcdf(file)) continue;
    opened++;
    let nc;
    try {
      nc = await openNetcdf(file);
      const kind = isStaticDriver(nc) ? 'driver' : isPalmOutput(nc) ? 'output' : null;
      if (kind) found.push({ file, kind, grid: horizontalGrid(nc) });
    } catch {
      // not readable as NetCDF: not a driver either
    } finally {
      nc?.close();
    }
  }
  return found;
}

function looksLikeNetcdf(file) {
  let fd;
  try {
    if (!fs.statSync(file).isFile()) return false;
    fd = fs.openSync(file, 'r');
    const head = Buffer.alloc(4);
    fs.readSync(fd, head, 0, 4, 0);
    return NETCDF_SIGNATURES.includes(head.toString('latin1'));
  } catch {
    return false;
  } finally {
    if (fd !== undefined) fs.closeSync(fd);
  }
}

/**
 * The static driver a PALM output on `grid` (horizontalGrid's) takes as its --buildings, and a
 * note for each driver beside it on other columns (a driver of another run is no output's).
 * @returns {{ driver: string | null, notes: string[] }}
 */
export function buildingsFor(grid, neighbours) {
  const drivers = neighbours.filter((entry) => entry.kind === 'driver');
  const driver = drivers.find((entry) => sameColumns(entry.grid, grid))?.file ?? null;
  const notes = drivers
    .filter((entry) => entry.file !== driver)
    .map(
      (entry) =>
        `${path.basename(entry.file)} beside it is a PALM static driver of other columns ` +
        `(${columnsText(entry.grid)}, this run ${columnsText(grid)}): not its buildings`,
    );
  return { driver, notes };
}

/** The report on a static driver (see the top): what it is, what it holds, how to use it. */
export function staticDriverReport(file, nc, neighbours) {
  const driver = readStaticDriver(nc);
  const outputs = neighbours.filter(
    (entry) => entry.kind === 'output' && sameColumns(entry.grid, driver.grid),
  );
  const lines = [
    `${file}: PALM static driver (${nc.format}): model input, not model output`,
    '  what: the input that gives a PALM run its terrain, building heights and ids, and surface ' +
      'types; it holds no results, so none of it converts as a variable',
    `  dimensions: ${driver.dimensions.map(([name, size]) => `${name} ${size}`).join(', ')}`,
    `  grid: ${columnsText(driver.grid)}, south-west corner ` +
      `${driver.grid ? driver.grid.corner.map(reportCoordinate).join(',') : '?'}, origin_z ` +
      `${reportCoordinate(driver.originZ)} m, crs ${driver.crs ?? 'none'}, rotation ` +
      `${reportNumber(driver.grid?.rotation ?? 0)}°`,
    ...holdingLines(driver),
  ];
  for (const output of outputs)
    lines.push(`  its run's output beside it: ${output.file} (the same columns)`);
  lines.push(...useLines(file, driver, outputs[0]?.file));
  return `${lines.join('\n')}\n`;
}

function holdingLines({ buildings, terrain, surfaces, cutCells }) {
  const range = (pair, units) =>
    pair[0] === pair[1]
      ? `${reportNumber(pair[0])} ${units}`
      : `${reportNumber(pair[0])} … ${reportNumber(pair[1])} ${units}`;
  const lines = [];
  if (buildings) {
    const parts = [
      buildings.count === null ? 'buildings (no building_id)' : `${buildings.count} building(s)`,
      buildings.ids ? `building_id ${range(buildings.ids, '').trim()}` : null,
      buildings.heights ? `heights ${range(buildings.heights, 'm')} (buildings_2d)` : null,
      buildings.layers
        ? `buildings_3d flags on ${buildings.layers.count} levels of z (${range(buildings.layers.z, 'm')})`
        : null,
    ];
    lines.push(`  buildings: ${parts.filter(Boolean).join(', ')}`);
  } else lines.push('  buildings: none (no buildings_2d or buildings_3d)');
  if (terrain)
    lines.push(
      `  terrain: zt ${range(terrain, 'm')}` +
        (terrain[1] > terrain[0]
          ? ' (buildings stand on its lowest; the terrain is not drawn yet)'
          : ' everywhere'),
    );
  if (surfaces.length > 0) lines.push(`  surfaces: ${surfaces.join(', ')}`);
  if (cutCells) lines.push('  cut-cell topography: cct_* (not read by Canyon)');
  return lines;
}

function useLines(file, driver, output) {
  if (!driver.buildings)
    return ['  use: none in Canyon: without buildings it gives --buildings nothing to draw'];
  const run = output ?? 'RUN_3d.000.nc';
  return [
    `  use: as --buildings of its run's output${output ? '' : ' (RUN_3d.000.nc)'}: ` +
      `npm run convert -- --out OUT --var ${shellWord(`theta=${run}:theta`)} --buildings ${shellWord(file)}` +
      (output
        ? ` (npm run convert -- --inspect ${shellWord(output)} gives all of its variables)`
        : ''),
    `  or alone, a dataset of its buildings only: npm run convert -- --out OUT --buildings ${shellWord(file)}`,
  ];
}

function columnsText(grid) {
  if (!grid) return 'columns unknown (no regular x, y)';
  const [nx, ny] = grid.columns;
  return `${nx}×${ny} columns of ${grid.spacing.map((v) => reportNumber(v)).join('×')} m`;
}
