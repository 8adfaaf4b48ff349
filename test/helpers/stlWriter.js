// STL files for tests: boxes as triangles, written as ASCII or binary STL.

/** The 12 triangles of an axis-aligned box [x0, y0, z0, x1, y1, z1], wound outward. */
export function boxTriangles([x0, y0, z0, x1, y1, z1]) {
  const p = (i) => [i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? z1 : z0];
  const quads = [
    [0, 2, 3, 1], // bottom
    [4, 5, 7, 6], // top
    [0, 1, 5, 4], // south
    [2, 6, 7, 3], // north
    [0, 4, 6, 2], // west
    [1, 3, 7, 5], // east
  ];
  return quads.flatMap(([a, b, c, d]) => [
    [p(a), p(b), p(c)],
    [p(a), p(c), p(d)],
  ]);
}

/** ASCII STL text of triangles [[x, y, z] × 3]. */
export function asciiStl(triangles) {
  const facets = triangles.map(
    (t) =>
      `facet normal 0 0 0\n outer loop\n${t.map((v) => `  vertex ${v.join(' ')}`).join('\n')}\n endloop\nendfacet`,
  );
  return `solid district\n${facets.join('\n')}\nendsolid district\n`;
}

/** Binary STL bytes of triangles [[x, y, z] × 3]. */
export function binaryStl(triangles) {
  const bytes = Buffer.alloc(84 + 50 * triangles.length);
  bytes.write('binary STL written by a Canyon test', 0, 'latin1');
  bytes.writeUInt32LE(triangles.length, 80);
  triangles.forEach((t, n) =>
    t.flat().forEach((value, v) => bytes.writeFloatLE(value, 84 + 50 * n + 12 + 4 * v)),
  );
  return bytes;
}

/**
 * One connected surface as uDALES writes its geometry: a height field on a lattice of `pitch`
 * metres over [0, sizeX] × [0, sizeY], ground (z = 0) wherever no block stands, a roof on each
 * block and walls where the height changes, every triangle sharing its corners with its
 * neighbours (no closed solids, no floors under the blocks). Blocks are [x0, y0, x1, y1, height]
 * on the lattice; triangles face the air (up, or out of the taller side).
 */
export function heightFieldTriangles([sizeX, sizeY], pitch, blocks) {
  const [nx, ny] = [sizeX / pitch, sizeY / pitch];
  const height = (i, j) => {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return null;
    const [x, y] = [(i + 0.5) * pitch, (j + 0.5) * pitch];
    const block = blocks.find(([x0, y0, x1, y1]) => x > x0 && x < x1 && y > y0 && y < y1);
    return block ? block[4] : 0;
  };
  const triangles = [];
  const quad = (a, b, c, d) => triangles.push([a, b, c], [a, c, d]);
  // a wall on the segment p → q (the air on its right seen from above), from low to high
  const wall = ([px, py], [qx, qy], low, high) =>
    quad([px, py, low], [qx, qy, low], [qx, qy, high], [px, py, high]);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) {
      const [x0, y0, x1, y1] = [i * pitch, j * pitch, (i + 1) * pitch, (j + 1) * pitch];
      const h = height(i, j);
      quad([x0, y0, h], [x1, y0, h], [x1, y1, h], [x0, y1, h]);
      const east = height(i + 1, j);
      if (east !== null && east < h) wall([x1, y0], [x1, y1], east, h);
      if (east !== null && east > h) wall([x1, y1], [x1, y0], h, east);
      const north = height(i, j + 1);
      if (north !== null && north < h) wall([x1, y1], [x0, y1], north, h);
      if (north !== null && north > h) wall([x0, y1], [x1, y1], h, north);
    }
  return triangles;
}

/**
 * Binary STL bytes as MATLAB's stlwrite.m writes them (uDALES's geometry tools use it): the
 * title "Created by stlwrite.m <date>" padded with spaces to 80 bytes, the count, then per
 * triangle its unit normal, its corners and a zero attribute.
 */
export function stlwriteBinary(triangles, date = '29-Apr-2022 07:10:05') {
  const bytes = Buffer.alloc(84 + 50 * triangles.length);
  bytes.write(`Created by stlwrite.m ${date}`.padEnd(80, ' '), 0, 'latin1');
  bytes.writeUInt32LE(triangles.length, 80);
  triangles.forEach(([a, b, c], n) => {
    const u = [0, 1, 2].map((axis) => b[axis] - a[axis]);
    const v = [0, 1, 2].map((axis) => c[axis] - a[axis]);
    const normal = [
      u[1] * v[2] - u[2] * v[1],
      u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0],
    ];
    const length = Math.hypot(...normal);
    [...normal.map((value) => value / length), ...a, ...b, ...c].forEach((value, f) =>
      bytes.writeFloatLE(value, 84 + 50 * n + 4 * f),
    );
  });
  return bytes;
}
