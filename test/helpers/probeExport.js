// Two probes of a small dataset as the plots hold them, for the exports' tests: values decoded
// from codes, a building's missing voxels at the bottom of the second column, uneven layers.
import { decodeValue } from '../../src/shared/valueEncoding.js';
import { codeQuantum } from '../../src/shared/valueFormat.js';

export const RANGE = [300.4289855957031, 306.40301513671875];
/** The code of voxel (i, j, k) at frame t (0 for the building's voxels, missing). */
export const code = (i, j, k, t) => (i === 3 && k < 2 ? 0 : 10 + 40 * k + 5 * i + 3 * j + 7 * t);

/** The options of probeTable and probeNetcdf, the dataset with a start time and a CRS or not. */
export function probeExport({ startTime = '2019-03-06T10:00:00.000Z', crs = 'EPSG:25830' } = {}) {
  const dataset = {
    name: 'test district',
    ...(startTime ? { startTime } : {}),
    times: [0, 30, 60, 90],
    grid: {
      dimensions: [5, 4, 4],
      spacing: [4, 4, 5],
      origin: [440000, 4474000, 650],
      crs,
      levels: [1, 3.5, 8, 15],
    },
    variables: {
      temperature: { kind: 'scalar', units: 'K', range: RANGE, longName: 'air temperature' },
    },
  };
  const probe = ([i, j, k]) => {
    const columns = dataset.times.map((_, t) =>
      Array.from({ length: 4 }, (_, level) => decodeValue(code(i, j, level, t), RANGE)),
    );
    return { voxel: [i, j, k], series: columns.map((column) => column[k]), columns };
  };
  return {
    dataset,
    variable: 'temperature',
    probes: [probe([1, 2, 2]), probe([3, 0, 2])],
    frame: 2,
    quantum: codeQuantum(RANGE),
    created: '2025-01-01T00:00:00Z',
  };
}
