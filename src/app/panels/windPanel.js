// The wind panel: the streamlines' seeding (plane at a height, grid, random; how many; how far
// apart) set on the StreamLineFlowStyle, and after each frame's lines the count, the time and the
// speed legend in m/s.
import { drawLegend } from '../legend.js';
import { viridis } from '../../shared/colorMap.js';

const byId = (id) => document.getElementById(id);

/** The inputs: element id, StreamLineFlowStyle field, key in the address's seeding. */
const CONTROLS = [
  ['wind-seeding', 'seeding', 'kind'],
  ['wind-height', 'height', 'height'],
  ['wind-count', 'count', 'count'],
  ['wind-separation', 'separation', 'separation'],
];

/**
 * @param {object} options wind (the wind VolumeData element, or null), variable (the dataset's
 *   vector variable), frameUrls, frame, seeding (from the address), onChange(seeding)
 */
export function windPanel({ wind, variable, frameUrls, frame, seeding, onChange }) {
  byId('wind-controls').hidden = !wind;
  if (!wind) return;
  const node = wind._x3domNode;
  node.setFrames(frameUrls);
  node.setFrame(frame, 0);
  const windStyle = byId('windStyle');
  for (const [id, field, key] of CONTROLS) {
    const input = byId(id);
    if (seeding) input.value = String(seeding[key]);
    windStyle.setAttribute(field, input.value);
    input.addEventListener('change', () => {
      windStyle.setAttribute(field, input.value);
      byId('wind-status').textContent = 'integrating…';
      onChange(
        Object.fromEntries(
          CONTROLS.map(([other, , name]) => [
            name,
            name === 'kind' ? byId(other).value : Number(byId(other).value),
          ]),
        ),
      );
    });
  }
  const heightFollows = () =>
    (byId('wind-height').disabled = byId('wind-seeding').value !== 'plane');
  heightFollows();
  byId('wind-seeding').addEventListener('change', heightFollows);
  // the line count, time and speed legend each time a frame's lines are in
  const table = new Uint8Array(1024);
  for (let code = 1; code < 256; code++) table.set([...viridis((code - 1) / 254), 255], 4 * code);
  const showLines = (lines) => {
    byId('wind-status').textContent =
      `${lines.lines} lines, integrated in ${lines.seconds.toFixed(2)} s`;
    byId('wind-legend-box').hidden = false;
    drawLegend(
      byId('wind-legend'),
      byId('wind-legend-ticks'),
      table,
      [1, 255],
      lines.range,
      variable.units ?? '',
    );
  };
  wind.addEventListener('streamlines', ({ detail }) => showLines(detail));
  if (node.streamlines) showLines(node.streamlines);
}
