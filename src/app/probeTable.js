// The probes' numbers as one long CSV table (RFC 4180, one header line, LF line ends), one row per
// value, which pandas.read_csv, R's read.csv and spreadsheets read as it is. The columns:
//   probe     the probe's number on the plots (1, 2, …: the pinned ones, then the current one)
//   series    'time': a value of the probe's time series (its voxel in every frame);
//             'profile': a value of its column in the frame shown (one row per layer)
//   time      seconds after the first frame (the profile's rows: the frame shown)
//   date      that time as an ISO 8601 date in UTC ('2019-03-06T10:00:30Z'); only when the
//             dataset has a startTime
//   x, y      metres from the grid's origin corner to the voxel's centre, in the grid's frame
//   z         metres above the grid's bottom face of the voxel's centre (its layer's height,
//             uneven layers included): the probed voxel's for 'time', each layer's for 'profile'
//   variable  the dataset's variable
//   value     its value, printed to the precision the data has (src/shared/valueFormat.js); empty where
//             the voxel is missing (a building)
//   units     the variable's units (empty when it has none)
import { utcStamps } from './utcTimes.js';
import { voxelCentre } from './probeCoordinates.js';
import { formatMeasured } from '../shared/valueFormat.js';

/**
 * @typedef {{ voxel: [number, number, number], series: number[], columns: number[][] }} ProbeValues
 * a probe as the plots hold it: its voxel, its value in every frame (NaN: missing) and its
 * column's values in every frame (columns[t][k])
 */

/**
 * The CSV text of the probes shown.
 * @param {{ dataset: object, variable: string, probes: ProbeValues[], frame: number,
 *   quantum: number | null }} options `frame` the frame shown (its profile goes out), `quantum` the
 *   values' precision (src/shared/valueFormat.js)
 * @returns {string}
 */
export function probeTable({ dataset, variable, probes, frame, quantum }) {
  const { grid, times } = dataset;
  const units = dataset.variables[variable].units ?? '';
  const dates = utcStamps(dataset.startTime, times);
  const header = ['probe', 'series', 'time', ...(dates ? ['date'] : [])];
  const rows = [[...header, 'x', 'y', 'z', 'variable', 'value', 'units']];
  const row = (number, series, t, [x, y, z], value) =>
    rows.push([
      number,
      series,
      metres(times[t]),
      ...(dates ? [dates[t]] : []),
      metres(x),
      metres(y),
      metres(z),
      variable,
      formatMeasured(value, quantum, ''),
      units,
    ]);
  probes.forEach((probe, n) => {
    const [x, y, z] = voxelCentre(grid, probe.voxel);
    probe.series.forEach((value, t) => row(n + 1, 'time', t, [x, y, z], value));
    probe.columns[frame].forEach((value, k) =>
      row(n + 1, 'profile', frame, [x, y, voxelCentre(grid, [0, 0, k])[2]], value),
    );
  });
  return rows.map((fields) => fields.map(csvField).join(',')).join('\n') + '\n';
}

/** Metres (and seconds) to the millimetre, without a float's trailing digits. */
function metres(value) {
  return String(Math.round(value * 1000) / 1000);
}

/** A field as CSV writes it: quoted when it holds a comma, a quote or a line end. */
function csvField(field) {
  const text = String(field);
  return /[",\r\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}
