// A small uDALES run for tests: a field dump with uDALES's axis names (xt, yt, zt centres; xm, ym,
// zm faces; time in "s"), θl on the centres and u, v, w on the faces, with the immersed
// boundary's own numbers inside one building, and that building as an STL file.
import fs from 'node:fs';
import path from 'node:path';
import { writeNetcdf3 } from './netcdf3Writer.js';
import { asciiStl, boxTriangles } from './stlWriter.js';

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
  const centres = (n, d) => Array.from({ length: n }, (_, i) => (i + 0.5) * d);
  const faces = (n, d) => Array.from({ length: n }, (_, i) => i * d);
  const axes = {
    time: [60, 120],
    zt: centres(NZ, SPACING[2]),
    zm: faces(NZ, SPACING[2]),
    yt: centres(NY, SPACING[1]),
    ym: faces(NY, SPACING[1]),
    xt: centres(NX, SPACING[0]),
    xm: faces(NX, SPACING[0]),
  };
  // the field on (time, z, y, x) axes; inside the building the immersed boundary's 0
  const field = (dims, f) => {
    const data = [];
    for (const t of axes.time)
      for (const z of axes[dims[0]])
        for (const y of axes[dims[1]])
          for (const x of axes[dims[2]]) data.push(inside([x, y, z]) ? 0 : f(t, x, y, z));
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
    path.join(folder, 'fielddump.nc'),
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
  fs.writeFileSync(path.join(folder, 'geometry.stl'), asciiStl(boxTriangles(UDALES_BUILDING)));
}
