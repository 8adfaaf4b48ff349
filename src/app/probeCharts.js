// The probe's two charts as uPlot options and data (plotsPanel.js draws them): the time series,
// its x axis the date and time in UTC when the dataset has a startTime (else seconds from the
// first frame), the frame shown marked; and the vertical profile, height on the vertical axis
// (uPlot's x scale turned upright: ori 1, bottom to top), the value along the bottom, gaps where
// voxels are missing. Both label their axes with their units. Plain options: no uPlot import, so
// Node can read them too; the UTC clock comes in as uPlot's tzDate.
import { startMilliseconds } from './utcTimes.js';
import { timeLabel } from './timeLabel.js';
import { voxelCentre } from './probeCoordinates.js';

// light axes on the dark panel, the value axis wide enough for '1013.25'
const AXIS = { stroke: '#bbb', grid: { stroke: '#333' }, labelSize: 20 };
const VALUE_AXIS_SIZE = 64;
const HEIGHT = 200;
/** The series' colours, pin n in COLOURS[n] (its marker in the 3D view too). */
export const COLOURS = [
  '#f2c14e',
  '#5fa8d3',
  '#e4572e',
  '#76b041',
  '#c879ff',
  '#ffffff',
  '#17bebb',
  '#f78764',
];

/**
 * @typedef {{ dataset: object, variable: string, probes: import('./probeTable.js').ProbeValues[],
 *   frame: number, width: number }} ChartInput
 */

/**
 * The time series' chart: x the frames' times (seconds since 1970 on a time scale in UTC when
 * the dataset has a startTime, else seconds from the first frame).
 * @param {ChartInput & { tzDate: (date: Date, zone: string) => Date }} input uPlot.tzDate
 * @returns {{ options: object, data: (number | null)[][] }}
 */
export function timeChart({ dataset, variable, probes, frame, width, tzDate }) {
  const start = startMilliseconds(dataset.startTime);
  const xs = start === null ? dataset.times : dataset.times.map((t) => start / 1000 + t);
  const utc = start !== null;
  const xAxis = utc
    ? { ...AXIS, label: 'time (UTC)', values: (chart, splits) => utcTicks(splits) }
    : { ...AXIS, label: 'time (s)' };
  return {
    options: {
      width,
      height: HEIGHT,
      title: `${quantity(dataset, variable)} over time`,
      ...(utc ? { tzDate: (seconds) => tzDate(new Date(seconds * 1000), 'Etc/UTC') } : {}),
      scales: { x: { time: utc }, y: { range: padded } },
      axes: [xAxis, { ...AXIS, size: VALUE_AXIS_SIZE, label: quantity(dataset, variable) }],
      series: [
        { label: xAxis.label, ...(utc ? { value: (chart, seconds) => utcText(seconds) } : {}) },
        ...probeSeries(probes),
      ],
      hooks: { draw: [(chart) => markTime(chart, xs[frame])] },
    },
    data: [xs, ...probes.map((probe) => probe.series.map(gap))],
  };
}

/**
 * The profile's chart: height (m) upright on the left, the value along the bottom.
 * @param {ChartInput} input
 * @returns {{ options: object, data: (number | null)[][] }}
 */
export function profileChart({ dataset, variable, probes, frame, width }) {
  const { grid, times } = dataset;
  const heights = Array.from(
    { length: grid.dimensions[2] },
    (_, k) => voxelCentre(grid, [0, 0, k])[2],
  );
  const when = timeLabel(times[frame], dataset.startTime ?? null);
  return {
    options: {
      width,
      height: HEIGHT + 40,
      title: `${quantity(dataset, variable)} against height (m), ${when}${dataset.startTime ? ' UTC' : ''}`,
      // uPlot's x scale holds the heights: turned upright (ori 1), low heights at the bottom
      // (dir 1); the values' scale lies along the bottom (ori 0), their axes' sides swapped
      scales: { x: { time: false, ori: 1, dir: 1 }, y: { ori: 0, range: padded } },
      axes: [
        { ...AXIS, side: 3, size: 48, space: 24, label: 'height (m)' },
        { ...AXIS, side: 2, label: quantity(dataset, variable) },
      ],
      series: [{ label: 'height (m)' }, ...probeSeries(probes)],
    },
    data: [heights, ...probes.map((probe) => probe.columns[frame].map(gap))],
  };
}

/** The variable with its units, as the charts label it: 'temperature (K)'. */
function quantity(dataset, variable) {
  const { units } = dataset.variables[variable];
  return units ? `${variable} (${units})` : variable;
}

function probeSeries(probes) {
  return probes.map((probe, n) => ({
    label: `${n + 1}: ${probe.voxel.join(', ')}`,
    stroke: COLOURS[n % COLOURS.length],
    spanGaps: false,
  }));
}

/**
 * Tick labels of a UTC time axis (splits in seconds since 1970): the clock, to the second only
 * when a tick needs it, and under it the date at the first tick and where the day changes.
 */
function utcTicks(splits) {
  const seconds = splits.some((split) => Math.round(split) % 60 !== 0);
  let day = null;
  return splits.map((split) => {
    const text = new Date(Math.round(split) * 1000).toISOString();
    const clock = text.slice(11, seconds ? 19 : 16);
    if (text.slice(0, 10) === day) return clock;
    day = text.slice(0, 10);
    return `${clock}\n${day}`;
  });
}

/** A UTC date and time for the legend: '2019-03-06 10:00:30'. */
function utcText(seconds) {
  if (seconds == null) return '--';
  return new Date(Math.round(seconds * 1000)).toISOString().slice(0, 19).replace('T', ' ');
}

/** The values' own range, a little wider (a steady value is not drawn against zero). */
function padded(chart, min, max) {
  const pad = (max - min) * 0.1 || Math.abs(max) * 1e-4 || 1;
  return [min - pad, max + pad];
}

/** NaN (missing) as a gap in the plot. */
function gap(value) {
  return Number.isNaN(value) ? null : value;
}

/** A vertical line at the current time. */
function markTime(chart, x) {
  const position = chart.valToPos(x, 'x', true);
  const { ctx, bbox } = chart;
  ctx.save();
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.6)';
  ctx.setLineDash([4, 4]);
  ctx.beginPath();
  ctx.moveTo(position, bbox.top);
  ctx.lineTo(position, bbox.top + bbox.height);
  ctx.stroke();
  ctx.restore();
}
