// A small uDALES run for tests: a field dump with uDALES's axis names (xt, yt, zt centres; xm, ym,
// zm faces; time in "s"), θl on the centres and u, v, w on the faces, with the immersed
// boundary's own numbers inside one building, and that building as an STL file; and a uDALES
// city, its geometry one connected surface with the ground, a whole-domain dump and one tile.
import fs from 'node:fs';
import path from 'node:path';
import { writeNetcdf3 } from './netcdf3Writer.js';
import { asciiStl, boxTriangles, heightFieldTriangles, stlwriteBinary } from './stlWriter.js';

/** The building, in metres: [x0, y0, z0, x1, y1, z1]. */
export const UDALES_BUILDING = [8, 6, 0, 16, 12, 8];
const [NX, NY, NZ] = [12, 10, 8];
const SPACING = [2, 2, 2];

const inside = ([x, y, z]) => {
  const [x0, y0, z0, x1, y1, z1] = UDALES_BUILDING;
  return x > x0 && x < x1 && y > y0 && y < y1 && z > z0 && z < z1;
};

/** Writes `folder`/fielddump.nc and `folder`/geometry.stl. */
export function writeUdalesRun(folder) {
  fs.mkdirSync(folder, { recursive: true });
  writeFieldDump(path.join(folder, 'fielddump.nc'), axesOf([0, 0], [NX, NY, NZ], SPACING), inside);
  fs.writeFileSync(path.join(folder, 'geometry.stl'), asciiStl(boxTriangles(UDALES_BUILDING)));
}

/**
 * A uDALES city in the manner of its example 101: blocks 16 m tall (one 10 m) standing on a
 * ground plane at z = 0, written as uDALES writes its geometry (one connected surface, ground
 * included, binary STL from MATLAB's stlwrite.m). Blocks [x0, y0, x1, y1, height] in metres.
 */
export const UDALES_CITY = {
  blocks: [
    [8, 8, 16, 16, 16],
    [20, 16, 36, 28, 16],
    [36, 32, 44, 36, 10],
  ],
  dimensions: [24, 20, 16],
  spacing: [2, 2, 2],
  // a parallel run on 2 × 2 cores: one core's tile, 12 × 10 columns
  tile: [12, 10],
};

/**
 * Writes `folder`/geom.STL, the whole domain's `folder`/fielddump.101.nc and one core's tile
 * of a parallel run, `folder`/fielddump.001.001.101.nc (myidx 1, myidy 1: its xt/yt, xm/ym are
 * the tile's positions in the domain), with the immersed boundary's 0 inside the blocks.
 * @returns {{ stl: string, whole: string, tile: string, tileOrigin: number[] }}
 */
export function writeUdalesCity(folder) {
  fs.mkdirSync(folder, { recursive: true });
  const { blocks, dimensions, spacing, tile } = UDALES_CITY;
  const size = [dimensions[0] * spacing[0], dimensions[1] * spacing[1]];
  const stl = path.join(folder, 'geom.STL');
  fs.writeFileSync(stl, stlwriteBinary(heightFieldTriangles(size, 4, blocks)));
  const solid = ([x, y, z]) =>
    blocks.some(([x0, y0, x1, y1, h]) => x > x0 && x < x1 && y > y0 && y < y1 && z < h);
  const whole = path.join(folder, 'fielddump.101.nc');
  writeFieldDump(whole, axesOf([0, 0], dimensions, spacing), solid);
  const tileFile = path.join(folder, 'fielddump.001.001.101.nc');
  writeFieldDump(tileFile, axesOf(tile, [...tile, dimensions[2]], spacing), solid);
  return {
    stl,
    whole,
    tile: tileFile,
    tileOrigin: [tile[0] * spacing[0], tile[1] * spacing[1], 0],
  };
}

/**
 * uDALES's axes of a core's part of the domain, `cells` columns from column `first` of the
 * whole: centres xt = dx·(0.5 + i) + myidx·imax·dx, faces xm = dx·i + myidx·imax·dx (and y).
 */
function axesOf([firstX, firstY], [nx, ny, nz], [dx, dy, dz]) {
  const centres = (n, d, first = 0) => Array.from({ length: n }, (_, i) => (first + i + 0.5) * d);
  const faces = (n, d, first = 0) => Array.from({ length: n }, (_, i) => (first + i) * d);
  return {
    time: [60, 120],
    zt: centres(nz, dz),
    zm: faces(nz, dz),
    yt: centres(ny, dy, firstY),
    ym: faces(ny, dy, firstY),
    xt: centres(nx, dx, firstX),
    xm: faces(nx, dx, firstX),
  };
}

/** A field dump on `axes`: θl on the centres, u, v, w on the faces, 0 where `solid`. */
function writeFieldDump(file, axes, solid) {
  // the field on (time, z, y, x) axes; inside the buildings the immersed boundary's 0
  const field = (dims, f) => {
    const data = [];
    for (const t of axes.time)
      for (const z of axes[dims[0]])
        for (const y of axes[dims[1]])
          for (const x of axes[dims[2]]) data.push(solid([x, y, z]) ? 0 : f(t, x, y, z));
    return data;
  };
  const variable = (name, dims, f) => ({
    name,
    dimensions: ['time', ...dims],
    type: 'float',
    data: field(dims, f),
  });
  const coordinate = (name) => ({
    name,
    dimensions: [name],
    type: 'double',
    attributes: { units: name === 'time' ? 's' : 'm' },
    data: axes[name],
  });
  fs.writeFileSync(
    file,
    writeNetcdf3({
      dimensions: Object.fromEntries(Object.entries(axes).map(([n, v]) => [n, v.length])),
      variables: [
        ...Object.keys(axes).map(coordinate),
        variable('thl', ['zt', 'yt', 'xt'], (t, x, y, z) => 300 + 0.01 * x - 0.02 * z + t / 600),
        variable('u', ['zt', 'yt', 'xm'], (t, x, y, z) => 2 + 0.1 * z),
        variable('v', ['zt', 'ym', 'xt'], () => 0.5),
        variable('w', ['zm', 'yt', 'xt'], (t, x) => 0.05 * Math.sin(x)),
      ],
    }),
  );
}
