// The change of a scalar from a chosen frame, derived at conversion with --anomaly-from FRAME:
// each voxel's value less the same voxel's at that frame ("relative to a chosen frame": how the
// street air warmed since sunrise, whatever the layering). Beside each level anomaly
// (derivedAnomaly.js), from the float32 values as spilled, a band of voxels at a time; missing
// where either value is; coded over a range symmetric about 0, as the anomaly.
import { eachRawBand, summarise } from './rawBands.js';

/** The quantity `derivedFrom` names, and the derived variable's name for a scalar. */
export const CHANGE_QUANTITY = 'change';
export const changeName = (name) => `${name}_change`;

/**
 * Writes `rawFiles[0]` − `rawFiles[1]` (a frame and the reference frame, float32 in voxel order,
 * NaN missing) to `rawFile`, and returns { min, max, missing } as writeAnomalyFrame does.
 * @param {{ rawFiles: string[], rawFile: string }} task
 * @param {number} [bandVoxels] about how many voxels a band holds
 */
export function writeChangeFrame({ rawFiles, rawFile }, bandVoxels) {
  const summary = { min: Infinity, max: -Infinity, missing: 0 };
  let change = null;
  eachRawBand(rawFiles, { output: rawFile, bandVoxels }, ([values, reference], length) => {
    change ??= new Float32Array(values.length);
    for (let n = 0; n < length; n++) change[n] = values[n] - reference[n];
    summarise(change, length, summary);
    return change;
  });
  return summary;
}

/**
 * The change of `base` (its variable `entry`) from frame `plan.anomalyFrom`: what describing it
 * and a frame's task need (derivedAnomaly.js deriveAnomalies).
 */
export function changeJob(base, entry, { plan, times, rawFile }) {
  const name = changeName(base);
  const frame = plan.anomalyFrom;
  const at = times?.[frame] === undefined ? '' : `, t = ${+times[frame].toPrecision(7)} s`;
  return {
    name,
    base,
    longName: `${entry.longName ?? base} change from frame ${frame}${at} (minus the same voxel then)`,
    derivedFrom: { variable: base, quantity: CHANGE_QUANTITY, frame },
    source: `${base} − ${base} at frame ${frame} in the same voxel, of the float values, at conversion`,
    leaveOut: 'leave out --anomaly-from',
    task: (t) => ({
      type: 'change',
      rawFiles: [rawFile(base, t), rawFile(base, frame)],
      rawFile: rawFile(name, t),
    }),
  };
}
