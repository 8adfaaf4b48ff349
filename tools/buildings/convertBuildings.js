// Turns a building source (one of those index.js lists: shapefile, CityGML, CityJSON, STL, a PALM
// static driver or a dataset's mask) into the dataset's buildings.x3d, in the grid's frame: metres
// east, north and up from the grid origin, in the grid's CRS (reprojected with proj4 when the
// source has another), so that the page places the buildings and the volume with no Transform
// between them. Buildings are streamed: read, triangulated and written one at a time.
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import {
  extrudeFootprintSteps,
  runStepsAsync,
  surfaceTrianglesSteps,
} from './geometry/buildingGeometry.js';
import { offThreadTriangulator } from './geometry/offThreadTriangulator.js';
import { X3dBuildingsWriter } from './x3dBuildingsWriter.js';
import { isGeographic, projector, utmZoneCrs } from './geometry/crs.js';
import { openBuildingSource } from './index.js';
import { footprintColumns } from './geometry/footprintColumns.js';
import { toGridFrame } from '../../src/shared/gridRotation.js';
import { layerCentre } from '../../src/shared/levels.js';

export const BUILDINGS_FILE = 'buildings.x3d';

const SEMANTICS = ['roof', 'wall', 'ground'];

/**
 * @param {object} options { buildings: file|'mask', heightField, heightUnit, storeyHeight, crs }
 * @param {{ grid: object|null, datasetFolder: string|null, outputFile: string }} target grid is
 *   the dataset's (null for a buildings-only dataset, whose frame is then chosen here)
 * @returns {Promise<{ grid: object, summary: object }>}
 */
export async function convertBuildings(options, target, hooks = {}) {
  const log = hooks.log ?? (() => {});
  const warn = hooks.warn ?? log;
  const source = await openBuildingSource(options.buildings, options, target.datasetFolder);
  const label = options.buildings === 'mask' ? source.format : path.basename(options.buildings);
  log(`buildings: ${label}: ${source.choice}`);
  const summary = {
    buildings: 0,
    parts: 0,
    outside: 0,
    degenerate: 0,
    distorted: 0,
    notFinite: 0,
    empty: 0,
    triangles: 0,
    shapes: 0,
  };
  const started = performance.now();
  const { grid } = target;
  const extent = grid?.dimensions ? grid.dimensions.map((n, a) => n * grid.spacing[a]) : null;
  // the grid's cells inside the buildings: extruded footprints (centre inside, between base and
  // roof) and the cells of sources that know them; they tell whether the buildings hide every
  // missing voxel
  const hidden = grid?.dimensions ? new Uint8Array(grid.dimensions.reduce((a, b) => a * b)) : null;
  const frame = await writeBuildings(source, options, target, {
    label,
    summary,
    extent,
    hidden,
    log,
  });
  const seconds = (performance.now() - started) / 1000;
  reportBuildings(summary, source.skipped, seconds, { log, warn });
  // sources of their own cells (mask blocks) mark them too
  if (hidden) source.markHidden?.(hidden, frame.grid);
  return { grid: frame.grid, summary: { ...summary, seconds, crs: frame.sourceCrs, hidden } };
}

/**
 * Reads, triangulates and writes the source's buildings one at a time into target.outputFile,
 * counting in `summary` what it writes and leaves out; returns the frame they were placed in
 * (fixed by the first building).
 */
async function writeBuildings(source, options, target, { label, summary, extent, hidden, log }) {
  let frame = null;
  let writer = null;
  const pause = pauser();
  // large footprints are triangulated in a worker: signals act while it works
  const triangulator = offThreadTriangulator();
  try {
    for await (const building of source.buildings()) {
      await pause();
      // NaN or infinite coordinates (a damaged file) would place nothing, or the origin nowhere
      if (!finiteBuilding(building)) {
        summary.notFinite++;
        continue;
      }
      if (!writer) {
        // fixed once the first building is read (CityGML names its CRS as it goes)
        frame = buildingsFrame(source, options, target.grid, building, log);
        writer = new X3dBuildingsWriter(target.outputFile, {
          crs: frame.grid.crs,
          origin: frame.grid.origin,
          source: label,
        });
      }
      const triangles = building.footprint
        ? await footprintTriangles(building, frame, { hidden, triangulator, summary })
        : await surfaceTriangles(building, frame, { triangulator, summary });
      // (null: a footprint without points)
      if (!triangles || !SEMANTICS.some((semantic) => triangles[semantic].length > 0)) {
        summary.empty++;
        continue;
      }
      if (extent && !overlaps(triangles, extent)) {
        summary.outside++;
        continue;
      }
      await writeBuilding(writer, building, triangles, { pause, summary });
    }
    if (summary.buildings === 0) throw noBuildings(options.buildings, summary, source.skipped);
    Object.assign(summary, writer.finish());
  } catch (error) {
    writer?.discard();
    throw error;
  } finally {
    await triangulator.close();
  }
  return frame;
}

/**
 * The frame the buildings are written in, from the source, the dataset's grid (null when there
 * is none) and the first building: { grid, transform (a source point to the grid's frame),
 * sourceCrs }.
 */
function buildingsFrame(source, options, grid, first, log) {
  const sourceCrs = source.crs ?? options.crs ?? null;
  if (source.gridFrame) return { ...modelFrame(source, grid, sourceCrs, log), sourceCrs };
  if (grid) {
    const transform = datasetTransform(options.buildings, grid, sourceCrs, log);
    return { grid, transform, sourceCrs };
  }
  return { ...ownFrame(source, sourceCrs, first, log), sourceCrs };
}

/** Geometry in the grid's frame (an STL, mask blocks): moved by the grid's place in it. */
function modelFrame(source, grid, sourceCrs, log) {
  // geometry in a grid's frame with no grid yet (an STL alone): its own frame is the grid's
  grid ??= { dimensions: null, spacing: null, origin: [0, 0, 0], crs: sourceCrs };
  // a source in the model's frame says where the grid lies in it (an STL of the whole
  // domain on one tile of a parallel run)
  const [ox, oy, oz] = source.gridOffset?.(grid) ?? [0, 0, 0];
  const transform =
    ox || oy || oz ? (point) => [point[0] - ox, point[1] - oy, point[2] - oz] : (point) => point;
  if (ox || oy || oz)
    log(`buildings: placed by the grid's origin ${[ox, oy, oz].join(',')} in their frame`);
  return { grid, transform };
}

/** Buildings on a map, joining a dataset's grid: reprojected into its CRS, from its origin. */
function datasetTransform(file, grid, sourceCrs, log) {
  if (!sourceCrs && grid.crs) {
    throw new InputError(
      `${file}: the buildings name no CRS and the dataset is in ${grid.crs}; give --crs EPSG:CODE for the buildings`,
    );
  }
  if (sourceCrs && !grid.crs) {
    throw new InputError(
      `${file}: the buildings are in ${String(sourceCrs).slice(0, 40)} but the dataset has no CRS; georeference the volume with --crs and --origin`,
    );
  }
  const project = projector(sourceCrs, grid.crs);
  const [ox, oy, oz] = grid.origin;
  // a grid turned on the map (PALM's rotation_angle): map offsets turned into its frame
  const rotation = grid.rotation ?? 0;
  const transform = (point) => {
    const [x, y] = project(point);
    const [gx, gy] = rotation ? toGridFrame([x - ox, y - oy], rotation) : [x - ox, y - oy];
    return [gx, gy, (point[2] ?? 0) - oz];
  };
  if (sourceCrs && sourceCrs !== grid.crs)
    log(`buildings: reprojected from ${String(sourceCrs).slice(0, 40)} to ${grid.crs}`);
  return transform;
}

/**
 * A buildings-only dataset's frame: a metric CRS (UTM for degrees), the origin near the
 * buildings (the source's extent, else the first building).
 */
function ownFrame(source, sourceCrs, first, log) {
  const targetCrs =
    sourceCrs && isGeographic(sourceCrs) ? utmZoneCrs(...firstPoint(first)) : sourceCrs;
  const project = projector(sourceCrs, targetCrs);
  // a header's extent that is not numbers (a damaged .shp bounding box) is no extent
  const extent = source.extent?.every(Number.isFinite) ? source.extent : null;
  const corner = extent ? project([extent[0], extent[1]]) : project(firstPoint(first));
  const origin = [Math.floor(corner[0]), Math.floor(corner[1]), extent ? Math.floor(extent[2]) : 0];
  const grid = {
    dimensions: null,
    spacing: null,
    origin,
    crs: targetCrs && /^EPSG:\d+$/.test(targetCrs) ? targetCrs : targetCrs ? 'WKT' : null,
  };
  const transform = (point) => {
    const [x, y] = project(point);
    return [x - origin[0], y - origin[1], (point[2] ?? 0) - origin[2]];
  };
  if (targetCrs !== sourceCrs)
    log(`buildings: reprojected from ${String(sourceCrs).slice(0, 40)} to ${targetCrs}`);
  return { grid, transform };
}

/**
 * A footprint extruded to its height, in the frame: { roof, wall, ground } triangles, or null
 * when it has no point; its cells marked in `hidden`.
 */
async function footprintTriangles(
  building,
  { grid, transform },
  { hidden, triangulator, summary },
) {
  // base null: the footprint stands on the ground, the grid's bottom face, whatever the
  // grid's origin height (PALM's origin_z is its terrain's); else an elevation on the map
  const { base } = building.footprint;
  const polygons = building.footprint.polygons.map((rings) =>
    rings.map((ring) => ring.map((point) => transform([point[0], point[1], base ?? 0]))),
  );
  // (a record may hold parts without points: no height to stand on, nothing to draw)
  const first = polygons.flat(2)[0];
  const z0 = first && (base === null ? 0 : first[2]);
  if (z0 === undefined) return null;
  if (hidden) {
    for (const rings of polygons) markFootprint(hidden, rings, z0, z0 + building.height, grid);
  }
  const triangles = { roof: [], wall: [], ground: [] };
  for (const rings of polygons) {
    const part = await runStepsAsync(
      extrudeFootprintSteps(rings, z0, z0 + building.height),
      triangulator.triangulate,
    );
    if (part.degenerate) summary.degenerate++;
    if (part.distorted) summary.distorted++;
    // (not push(...list): a footprint of 10⁶ vertices would overflow the stack)
    for (const semantic of SEMANTICS)
      for (const triangle of part[semantic]) triangles[semantic].push(triangle);
  }
  return triangles;
}

/** A building's surfaces (from a file, or blocks) triangulated in the frame. */
async function surfaceTriangles(building, { transform }, { triangulator, summary }) {
  const surfaces = building.surfaces.map((surface) => ({
    semantic: surface.semantic,
    rings: surface.rings.map((ring) => ring.map(transform)),
  }));
  const triangles = await runStepsAsync(
    surfaceTrianglesSteps(surfaces, { trustOrientation: building.oriented }),
    triangulator.triangulate,
  );
  summary.degenerate += triangles.degenerate;
  summary.distorted += triangles.distorted;
  return triangles;
}

/** Adds one building's triangles to the file, letting the event loop run between steps. */
async function writeBuilding(writer, building, triangles, { pause, summary }) {
  const height = building.height ?? heightOf(triangles);
  // extruded footprints and blocks Canyon made face outward by construction; a file's
  // surfaces are oriented as a whole (surfaceTriangles) but may hold single faces wound inward
  const outward = Boolean(building.footprint || building.oriented);
  const steps = writer.adding({ id: building.id, height }, triangles, { outward });
  let step;
  while (!(step = steps.next()).done) await pause();
  if (step.value) {
    summary.buildings++;
    summary.parts += building.parts ?? 0;
  }
}

/** The summary line, and a warning for each kind of building left out or drawn as it could. */
function reportBuildings(summary, skipped, seconds, { log, warn }) {
  log(
    `buildings: ${summary.buildings} buildings${summary.parts ? ` (${summary.parts} parts)` : ''}, ${summary.triangles} triangles in ${summary.shapes} shapes, ${seconds.toFixed(2)} s`,
  );
  for (const [reason, count] of Object.entries(skipped))
    warn(`warning: buildings: skipped ${count} ${reason}`);
  if (summary.outside)
    warn(
      `warning: buildings: ${summary.outside} building(s) lie outside the grid and were left out`,
    );
  if (summary.degenerate)
    warn(`warning: buildings: ${summary.degenerate} degenerate polygon(s) (no area) left out`);
  if (summary.notFinite)
    warn(
      `warning: buildings: ${summary.notFinite} building(s) with coordinates that are not finite numbers left out`,
    );
  if (summary.distorted)
    warn(
      `warning: buildings: ${summary.distorted} self-intersecting polygon(s) triangulated as well as possible`,
    );
}

/** Why no building was written: each reason counted, with what to check. */
function noBuildings(file, summary, skipped) {
  const reasons = [
    [summary.outside, 'lie outside the grid (check the CRS and --origin)'],
    [summary.notFinite, 'have coordinates that are not finite numbers (a damaged file?)'],
    [summary.empty, 'are degenerate: no polygon with an area'],
  ].filter(([count]) => count > 0);
  if (reasons.length === 0)
    return new InputError(`${file}: no buildings to convert${describeSkipped(skipped)}`);
  if (summary.outside > 0 && reasons.length === 1)
    return new InputError(
      `${file}: none of the buildings lies on the grid (${summary.outside} outside it); check the CRS and --origin`,
    );
  return new InputError(
    `${file}: no building to convert: ${reasons.map(([count, why]) => `${count} ${why}`).join('; ')}${describeSkipped(skipped)}`,
  );
}

/** Whether every coordinate of a building's footprint or surfaces is a finite number. */
function finiteBuilding(building) {
  const rings = building.footprint
    ? building.footprint.polygons.flat()
    : building.surfaces.flatMap((surface) => surface.rings);
  for (const ring of rings)
    for (const point of ring)
      if (!(
        Number.isFinite(point[0]) &&
        Number.isFinite(point[1]) &&
        (point[2] ?? 0) - (point[2] ?? 0) === 0
      ))
        return false;
  return Number.isFinite(building.footprint?.base ?? 0);
}

function firstPoint(building) {
  const point = building.footprint
    ? building.footprint.polygons[0][0][0]
    : building.surfaces[0].rings[0][0];
  return [point[0], point[1]];
}

function overlaps(triangles, extent) {
  for (const list of Object.values(triangles)) {
    if (!Array.isArray(list)) continue;
    for (const triangle of list) {
      for (const [x, y] of triangle)
        if (x >= 0 && y >= 0 && x <= extent[0] && y <= extent[1]) return true;
    }
  }
  return false;
}

function heightOf(triangles) {
  let low = Infinity;
  let high = -Infinity;
  for (const list of [triangles.roof, triangles.wall, triangles.ground]) {
    for (const triangle of list) {
      for (const point of triangle) {
        low = Math.min(low, point[2]);
        high = Math.max(high, point[2]);
      }
    }
  }
  return Number.isFinite(low) ? high - low : 0;
}

function describeSkipped(skipped) {
  const entries = Object.entries(skipped);
  return entries.length
    ? ` (skipped: ${entries.map(([reason, count]) => `${count} ${reason}`).join(', ')})`
    : '';
}

/**
 * Lets the event loop run (a signal's handler above all: Ctrl-C must act within a second) when
 * 50 ms of work have passed since it last did; an async generator of sources read from memory
 * would otherwise never let it.
 */
function pauser(every = 50) {
  let last = performance.now();
  return async () => {
    if (performance.now() - last < every) return;
    await new Promise(setImmediate);
    last = performance.now();
  };
}

/** Marks the cells of `grid` inside a footprint [outer, ...holes] between base and top (metres). */
function markFootprint(cells, rings, base, top, grid) {
  const [nx, ny, nz] = grid.dimensions;
  footprintColumns(rings, grid, (i, j) => {
    for (let k = 0; k < nz; k++) {
      const z = layerCentre(grid, k);
      if (z >= base && z < top) cells[i + nx * (j + ny * k)] = 1;
    }
  });
}
