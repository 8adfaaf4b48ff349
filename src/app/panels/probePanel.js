// The probe (its fieldset, made here): a click on the 3D view (not a drag) asks what is there.
// The ray under the pointer is marched through the frame shown, from its decoded codes and the
// transfer function's opacity (src/shared/probeRay.js), so the value is the voxel's own; a
// building nearer than that is reported instead, with its id and height from buildings.x3d's
// metadata. The panel shows the value with units, the voxel, its position in the grid (metres)
// and on the map, its height above the ground and the frame's time. Each result is the 'probe'
// event (the plots and the section map follow it).
import { probeRay, PROBE_THRESHOLD } from '../../shared/probeRay.js';
import { decodeValue } from '../../shared/valueEncoding.js';
import { fromGridFrame, worldToGrid } from '../../shared/gridRotation.js';
import { frameVolume } from '../frameVolume.js';
import { timeLabel } from '../timeLabel.js';

const byId = (id) => document.getElementById(id);
const CLICK_PIXELS = 4;
const MARKUP = `<fieldset id="probe">
  <legend>Probe</legend>
  <div id="probe-result">Click the view (without dragging) to see what is there.</div>
</fieldset>`;

export const probePanel = {
  name: 'probe',
  keys: [],
  /** @returns {{ probeAt(x: number, y: number): Promise<object|null>, last: object|null }} */
  mount({ dataset, variable, frameUrls, scene, sidebar, current, panels, emit }) {
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    return wireProbe({
      x3dElement: scene.x3dElement,
      dataset,
      variable,
      frameUrls,
      time: panels.time,
      editor: panels.transfer,
      opacity: () => current.opacity,
      onProbe: (result) => emit('probe', result),
    });
  },
};

/**
 * @param {object} options x3dElement, dataset, variable (its name), frameUrls, time (the
 *   TimeControls), editor (the transfer function), opacity() (the global opacity factor),
 *   onProbe(result) (after each probe; the probe resolves once it has)
 * @returns {{ probeAt(x: number, y: number): Promise<object|null>, last: object|null }}
 */
function wireProbe({ x3dElement, dataset, variable, frameUrls, time, editor, opacity, onProbe }) {
  const entry = dataset.variables[variable];
  const rotation = dataset.grid.rotation ?? 0;
  const panel = {
    last: null,
    async probeAt(x, y) {
      const viewarea = x3dElement.runtime.canvas.doc._viewarea;
      const ray = viewarea.calcViewRay(x, y);
      const start = worldToGrid([ray.pos.x, ray.pos.y, ray.pos.z], rotation);
      const direction = worldToGrid([ray.dir.x, ray.dir.y, ray.dir.z], rotation);
      const length = Math.hypot(...direction);
      const building = pickBuilding(x3dElement, x, y, start, direction, rotation);
      const index = Math.min(frameUrls.length - 1, Math.floor(time.position));
      const table = editor.table;
      const factor = opacity();
      const march = (codes) =>
        probeRay(codes, dataset.grid, start, direction, (code) =>
          Math.min(1, (table[4 * code + 3] / 255) * factor),
        );
      // the voxels the ray crosses (a march that sees nothing), then the march over their codes
      const voxels = [];
      march((i, j, k) => (voxels.push([i, j, k]), 0));
      const frame = await frameVolume(frameUrls[index], dataset.atlas, dataset.grid.dimensions, [
        { voxels },
      ]);
      const hit = march(frame.code);
      const seconds = dataset.times[index];
      const when = timeLabel(seconds, dataset.startTime ?? null);
      const hitDistance = hit ? hit.distance : Infinity;
      const result =
        building && building.distance * length <= hitDistance
          ? { kind: 'building', ...building, time: when }
          : hit
            ? {
                kind: 'volume',
                variable,
                value: decodeValue(hit.code, entry.range),
                units: entry.units ?? '',
                voxel: hit.voxel,
                position: hit.position,
                time: when,
              }
            : null;
      panel.last = result;
      show(result, dataset, rotation);
      await onProbe(result);
      return result;
    },
  };
  wireClicks(x3dElement, (x, y) => panel.probeAt(x, y));
  return panel;
}

/** Calls `probe(x, y)` (canvas pixels) for clicks on the view that are not the end of a drag. */
function wireClicks(x3dElement, probe) {
  const canvas = x3dElement.querySelector('canvas');
  let down = null;
  canvas.addEventListener('mousedown', (event) => (down = [event.clientX, event.clientY]));
  canvas.addEventListener('mouseup', (event) => {
    if (!down || event.button !== 0) return;
    const moved = Math.hypot(event.clientX - down[0], event.clientY - down[1]);
    down = null;
    if (moved > CLICK_PIXELS) return;
    const box = canvas.getBoundingClientRect();
    const scale = canvas.width / box.width;
    probe((event.clientX - box.left) * scale, (event.clientY - box.top) * scale);
  });
}

/**
 * The building under a pixel from x3dom's pick, with its id and height from the Shape's metadata
 * (the triangle hit, found by the pick point, tells which building of the Shape): null if none.
 */
function pickBuilding(x3dElement, x, y, start, direction, rotation) {
  const pick = x3dElement.runtime.shootRay(x, y);
  let shape = pick.pickObject;
  while (shape && shape.nodeName?.toLowerCase() !== 'shape') shape = shape.parentNode;
  if (!pick.pickPosition || !shape) return null;
  const point = worldToGrid(
    [pick.pickPosition.x, pick.pickPosition.y, pick.pickPosition.z],
    rotation,
  );
  const length2 = direction.reduce((sum, value) => sum + value * value, 0);
  const distance =
    point.reduce((sum, value, axis) => sum + (value - start[axis]) * direction[axis], 0) / length2;
  const metadata = (name) => shape.querySelector(`[name="${name}"]`)?.getAttribute('value') ?? '';
  const ids = [...metadata('id').matchAll(/"([^"]*)"/g)].map((match) => match[1]);
  if (ids.length === 0) return { distance, position: point, id: null, height: null };
  const heights = metadata('height').trim().split(/\s+/).map(Number);
  const firsts = metadata('firstTriangle').trim().split(/\s+/).map(Number);
  const triangle = nearestTriangle(shape, point);
  let n = 0;
  while (n + 1 < firsts.length && firsts[n + 1] <= triangle) n++;
  return { distance, position: point, id: ids[n], height: heights[n] };
}

/** The index of the Shape's triangle nearest to a point (grid metres). */
function nearestTriangle(shape, point) {
  const set = descendant(shape, 'indexedtriangleset');
  const index = (set?.getAttribute('index') ?? '').trim().split(/\s+/).map(Number);
  const positions = (descendant(set, 'coordinate')?.getAttribute('point') ?? '')
    .trim()
    .split(/\s+/)
    .map(Number);
  let best = 0;
  let bestDistance = Infinity;
  for (let t = 0; 3 * t + 2 < index.length; t++) {
    // the distance to the triangle's centroid, enough to tell buildings apart
    let d = 0;
    for (let axis = 0; axis < 3; axis++) {
      const centroid =
        (positions[3 * index[3 * t] + axis] +
          positions[3 * index[3 * t + 1] + axis] +
          positions[3 * index[3 * t + 2] + axis]) /
        3;
      d += (centroid - point[axis]) ** 2;
    }
    if (d < bestDistance) [best, bestDistance] = [t, d];
  }
  return best;
}

/** The first element below `root` of a tag name, whatever its case (inlined X3D is XML). */
function descendant(root, name) {
  if (!root) return null;
  for (const child of root.children) {
    if (child.nodeName.toLowerCase() === name) return child;
    const found = descendant(child, name);
    if (found) return found;
  }
  return null;
}

/** The panel's text. */
function show(result, dataset, rotation) {
  const box = byId('probe-result');
  if (!result) {
    box.textContent = `Nothing there: the ray meets no voxel more than ${PROBE_THRESHOLD * 100} % opaque, nor a building.`;
    return;
  }
  const metres = (values) => values.map((value) => value.toFixed(1)).join(', ');
  const [x, y, z] = result.position;
  const [east, north] = rotation ? fromGridFrame([x, y], rotation) : [x, y];
  const map = [
    dataset.grid.origin[0] + east,
    dataset.grid.origin[1] + north,
    dataset.grid.origin[2] + z,
  ];
  const lines =
    result.kind === 'building'
      ? [
          `building ${result.id ?? '(no id)'}${result.height !== null ? `, ${result.height} m high` : ''}`,
        ]
      : [
          `${result.variable} = ${Number(result.value.toPrecision(5))} ${result.units}`.trim(),
          `voxel ${result.voxel.join(', ')}`,
        ];
  lines.push(
    `grid ${metres(result.position)} m`,
    `map ${metres(map)}${dataset.grid.crs ? ` (${dataset.grid.crs})` : ''}`,
    `${z.toFixed(1)} m above the ground`,
    result.time,
  );
  box.replaceChildren(
    ...lines.map((line) => Object.assign(document.createElement('div'), { textContent: line })),
  );
}
