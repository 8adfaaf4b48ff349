// A scenario difference: two datasets of one grid (the same run with a green roof, a new
// building) become a third whose scalar variables are A − B, frame by frame, coded over a range
// symmetric about zero (so the viewer's diverging colours put "no change" in the middle). Frames
// are decoded one pair at a time, so memory stays at a few frames whatever the run's length. A
// voxel missing in either is missing in the difference. The buildings of A and of B both travel.
import fs from 'node:fs';
import path from 'node:path';
import { InputError } from '../support/InputError.js';
import { OutputFolder } from '../io/OutputFolder.js';
import { readDatasetJson, readFrameCodes } from '../io/datasetReader.js';
import { writePng } from '../io/pngFile.js';
import { decodeValue, encodeScalarField } from '../../src/shared/valueEncoding.js';
import { packAtlas } from '../../src/shared/atlasLayout.js';
import { DATASET_FILE, datasetJsonText, newDataset } from '../../src/shared/dataset/contract.js';

/**
 * @param {{ out: string, a: string, b: string, name?: string }} options dataset folders
 * @param {{ log?: (line: string) => void }} [hooks]
 * @returns {object} the dataset.json written
 */
export function differenceDataset(options, hooks = {}) {
  const log = hooks.log ?? (() => {});
  const a = readDatasetJson(options.a);
  const b = readDatasetJson(options.b);
  sameGrid(options, a, b);
  const names = Object.keys(a.variables).filter(
    (name) => a.variables[name].kind === 'scalar' && b.variables[name]?.kind === 'scalar',
  );
  if (names.length === 0)
    throw new InputError(
      `${options.a} and ${options.b} share no scalar variable (${Object.keys(a.variables).join(', ')} against ${Object.keys(b.variables).join(', ')})`,
    );
  const output = new OutputFolder(options.out, { inputs: [options.a, options.b], warn: log });
  try {
    const dataset = {
      ...newDataset(options.name ?? `${a.name} − ${b.name}`),
      grid: a.grid,
      atlas: a.atlas,
      times: a.times,
      ...(a.startTime ? { startTime: a.startTime } : {}),
      variables: {},
      difference: { a: path.resolve(options.a), b: path.resolve(options.b) },
    };
    for (const name of names) {
      dataset.variables[name] = differenceVariable(output, options, a, b, name);
      log(`${name}: ${a.name} − ${b.name}, range ${dataset.variables[name].range.join(':')}`);
    }
    copyBuildings(output, options, a, b, dataset);
    fs.writeFileSync(output.path(DATASET_FILE), datasetJsonText(dataset));
    output.commit();
    return dataset;
  } catch (error) {
    output.discard();
    throw error;
  }
}

/** Refuses datasets whose grids or frames differ, saying how. */
function sameGrid(options, a, b) {
  const keys = ['dimensions', 'spacing', 'origin', 'crs', 'levels', 'rotation'];
  for (const key of keys) {
    const [p, q] = [JSON.stringify(a.grid?.[key] ?? null), JSON.stringify(b.grid?.[key] ?? null)];
    if (p !== q)
      throw new InputError(
        `${options.a} and ${options.b}: their grids differ in ${key} (${p} against ${q}); a difference needs one grid`,
      );
  }
  if (a.times.length !== b.times.length)
    throw new InputError(
      `${options.a} has ${a.times.length} frame(s) but ${options.b} has ${b.times.length}; a difference needs the same frames`,
    );
}

/** One variable's A − B in every frame: two passes, the range first, then the codes. */
function differenceVariable(output, options, a, b, name) {
  const frames = a.variables[name].frames.length;
  const difference = (t) => {
    const [ca, cb] = [a, b].map((dataset, n) =>
      readFrameCodes(n === 0 ? options.a : options.b, dataset, name, t),
    );
    const [ra, rb] = [a.variables[name].range, b.variables[name].range];
    const values = new Float32Array(ca.length);
    for (let v = 0; v < values.length; v++)
      values[v] = decodeValue(ca[v], ra) - decodeValue(cb[v], rb);
    return values;
  };
  let extent = 0;
  for (let t = 0; t < frames; t++)
    for (const value of difference(t)) if (Math.abs(value) > extent) extent = Math.abs(value);
  const range = extent > 0 ? [-extent, extent] : [-1, 1];
  fs.mkdirSync(output.path(name), { recursive: true });
  const digits = Math.max(3, String(frames - 1).length);
  const files = [];
  for (let t = 0; t < frames; t++) {
    const { codes } = encodeScalarField(difference(t), range);
    const file = `${name}/${String(t).padStart(digits, '0')}.png`;
    const image = packAtlas(codes, a.atlas, 1);
    writePng(output.path(file), image, a.atlas.width, a.atlas.height, 1, {
      'canyon:atlas': JSON.stringify(a.atlas),
      'canyon:variable': JSON.stringify({
        name,
        kind: 'scalar',
        units: a.variables[name].units ?? null,
        range,
        spacing: a.grid.spacing,
      }),
    });
    files.push(file);
  }
  return {
    kind: 'scalar',
    units: a.variables[name].units ?? null,
    longName: `${a.variables[name].longName ?? name}: ${a.name} − ${b.name}`,
    range,
    encoding: 'uint8',
    missing: 0,
    frames: files,
  };
}

/** A's buildings as the dataset's, B's beside them (buildings-b.x3d), when they have any. */
function copyBuildings(output, options, a, b, dataset) {
  if (a.buildings) {
    fs.copyFileSync(path.join(options.a, a.buildings), output.path('buildings.x3d'));
    dataset.buildings = 'buildings.x3d';
    if (a.buildingsExtent) dataset.buildingsExtent = a.buildingsExtent;
  }
  if (b.buildings) {
    fs.copyFileSync(path.join(options.b, b.buildings), output.path('buildings-b.x3d'));
    dataset.difference.buildingsB = 'buildings-b.x3d';
  }
}
