// WRF's vertical levels in metres. WRF's layers follow the terrain and the pressure: their
// heights differ from column to column and from hour to hour, and the file gives them as the
// geopotential PH + PHB on the full levels (the layer faces, bottom_top_stag). Canyon's grid has
// one set of layers for the whole volume (grid.levels), so:
//  - the faces are the mean over the domain's columns (and all time steps of all files) of each
//    full level's height above the ground, (PH + PHB) / g − HGT (the lowest full level where the
//    file has no HGT: it is the terrain), with the bottom face at the ground, 0;
//  - the layers' centres (WRF's mass levels, where T, P, U, V … are) lie halfway between
//    their faces: they are grid.levels, and spacing[2] is the top face / nz, the mean thickness;
//  - every frame, each column's values are interpolated linearly in height from that column's
//    own mass levels (the midpoints of its faces, from that frame's PH + PHB) onto those centres.
//    A centre below that column's lowest mass level takes the lowest value (it lies in the
//    lowest layer), one above its top mass level the top value up to the column's top face, and
//    one above that face (over high terrain: the model top is a pressure, so the top lies lower
//    above high ground) or below its ground is missing.
// Heights are above the local ground: the grid's bottom face is the terrain in every column,
// where buildings stand.

/** Gravity, as WRF and wrf-python take it (module_model_constants g). */
export const GRAVITY = 9.81;

/** Whether a file gives the geopotential of its levels. */
export function hasGeopotential(nc) {
  return nc.variables.has('PH') && nc.variables.has('PHB');
}

/**
 * The mean faces of the files' layers in metres above the ground (bottom 0), and their centres.
 * @returns {{ faces: number[], centres: number[], frames: number, ground: string } | null} null
 *   when a file lacks PH or PHB
 */
export function meanLevels(files) {
  if (!files.every(hasGeopotential)) return null;
  const [faceCount, ny, nx] = files[0].variables.get('PH').shape.slice(-3);
  const sums = new Float64Array(faceCount);
  let frames = 0;
  for (const nc of files) {
    const steps = timeSteps(nc, 'PH');
    for (let t = 0; t < steps; t++) {
      const faces = columnFaces(nc, t);
      for (let k = 0; k < faceCount; k++) {
        let sum = 0;
        for (let c = 0; c < nx * ny; c++) sum += faces[c + nx * ny * k];
        sums[k] += sum / (nx * ny);
      }
      frames++;
    }
  }
  const faces = Array.from(sums, (sum, k) => (k === 0 ? 0 : sum / frames));
  const centres = faces.slice(1).map((top, k) => (faces[k] + top) / 2);
  return { faces, centres, frames, ground: files[0].variables.has('HGT') ? 'HGT' : 'PH+PHB' };
}

/**
 * Each column's full-level heights above its ground at time step t, in metres:
 * faces[c + nx·ny·k] for column c = i + nx·j and full level k.
 */
export function columnFaces(nc, t) {
  const geopotential = readUnpacked(nc, 'PH', t);
  const base = readUnpacked(nc, 'PHB', t);
  const [faceCount, ny, nx] = nc.variables.get('PH').shape.slice(-3);
  const columns = nx * ny;
  const ground = nc.variables.has('HGT') ? readUnpacked(nc, 'HGT', t) : null;
  const faces = new Float64Array(faceCount * columns);
  for (let n = 0; n < faces.length; n++) faces[n] = (geopotential[n] + base[n]) / GRAVITY;
  for (let c = 0; c < columns; c++) {
    const floor = ground ? ground[c] : faces[c];
    for (let k = 0; k < faceCount; k++) faces[c + columns * k] -= floor;
  }
  return faces;
}

/**
 * Interpolates, in place, each column of values (voxel order, nz layers at that column's own
 * mass levels) onto the layer centres, from the column's faces (columnFaces); see the top.
 */
export function followTerrain(values, [nx, ny, nz], faces, centres) {
  const columns = nx * ny;
  const heights = new Float64Array(nz);
  const column = new Float64Array(nz);
  for (let c = 0; c < columns; c++) {
    for (let k = 0; k < nz; k++) {
      heights[k] = (faces[c + columns * k] + faces[c + columns * (k + 1)]) / 2;
      column[k] = values[c + columns * k];
    }
    const top = faces[c + columns * nz];
    let below = 0;
    for (let k = 0; k < nz; k++) {
      const height = centres[k];
      let value;
      if (height < 0 || height > top) value = NaN;
      else if (height <= heights[0]) value = column[0];
      else if (height >= heights[nz - 1]) value = column[nz - 1];
      else {
        while (heights[below + 1] < height) below++;
        const weight = (height - heights[below]) / (heights[below + 1] - heights[below]);
        value = column[below] + weight * (column[below + 1] - column[below]);
      }
      values[c + columns * k] = value;
    }
  }
  return values;
}

/** The number of time steps of a variable (1 without a time dimension). */
function timeSteps(nc, name) {
  const variable = nc.variables.get(name);
  return variable.shape.length === 4 ? variable.shape[0] : 1;
}

/** Time step t of a (Time,) … variable, or the whole of one without time, unpacked. */
export function readUnpacked(nc, name, t) {
  const variable = nc.variables.get(name);
  const timed = variable.dimensions.length > 0 && /^(time|times)$/i.test(variable.dimensions[0]);
  const raw = nc.read(name, timed ? { 0: Math.min(t, variable.shape[0] - 1) } : {});
  const scale = Number(variable.attributes.scale_factor ?? 1);
  const offset = Number(variable.attributes.add_offset ?? 0);
  const out = new Float64Array(raw.length);
  for (let n = 0; n < raw.length; n++) out[n] = Number(raw[n]) * scale + offset;
  return out;
}
