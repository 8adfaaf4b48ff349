// The probe (its fieldset, made here): a click on the 3D view (not a drag) asks what is there,
// and the answer names what the user sees first along the ray under the pointer:
//   a building (x3dom's pick of a buildings Shape; its id and height from buildings.x3d's
//     metadata), a section plane (the pick of a section's Shape: the variable's value at the
//     point), both ending the ray as they end the ray caster's;
//   the volume, marched through the frame shown from its codes and the transfer function's
//     opacity (src/shared/probeRay.js): where it becomes 50 % opaque in front of them; else the
//     lowest air above the ground where the ray meets it (a street, under a clear volume); else,
//     for a ray to the sky or on beyond the grid, the first voxel with a value it crossed;
//   the ground, where the ray meets it beyond the grid without crossing the volume, or under a
//     column with no value.
// Values are the file's own where the dataset has them (src/app/voxelValues.js), else decoded
// from the codes with their step said. The result keeps the voxel's indices for tools; the
// panel names it by its position in metres (src/app/probeText.js). Each result is the 'probe'
// event (the plots and the section map follow it).
import { probeRay } from '../../shared/probeRay.js';
import { heightToLayer, layerCentre } from '../../shared/levels.js';
import { worldToGrid } from '../../shared/gridRotation.js';
import { sampleValue } from '../../shared/sectionSample.js';
import { frameVolume } from '../frameVolume.js';
import { openValues } from '../voxelValues.js';
import { pickShape } from '../scenePick.js';
import { mapCoordinates, probeLines } from '../probeText.js';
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
  mount({ dataset, base, variable, frameUrls, scene, sidebar, current, panels, on, emit }) {
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    // the sections drawn (sectionPanel.js mounts after this panel): their layer and cell
    const sections = { horizontal: null, vertical: null };
    on('sections', (drawn) => Object.assign(sections, drawn));
    return wireProbe({
      x3dElement: scene.x3dElement,
      dataset,
      variable,
      values: openValues(dataset, base, variable),
      frameUrls,
      time: panels.time,
      editor: panels.transfer,
      opacity: () => current.opacity,
      // the view's heights stretched (cameraPanel.js): the probe reads true metres
      exaggerate: () => current.exaggerate ?? 1,
      sections,
      onProbe: (result) => emit('probe', result),
    });
  },
};

/**
 * @param {object} options x3dElement, dataset, variable (its name), values (openValues),
 *   frameUrls, time (the TimeControls), editor (the transfer function), exaggerate() (the
 *   view's vertical exaggeration), opacity() (the global
 *   opacity factor), sections (the last drawn), onProbe(result) (after each probe; the probe
 *   resolves once it has)
 * @returns {{ probeAt(x: number, y: number): Promise<object|null>, last: object|null }}
 */
function wireProbe(options) {
  const { x3dElement, dataset, time, frameUrls, exaggerate, onProbe } = options;
  const rotation = dataset.grid.rotation ?? 0;
  const panel = {
    last: null,
    async probeAt(x, y) {
      const viewarea = x3dElement.runtime.canvas.doc._viewarea;
      const ray = viewarea.calcViewRay(x, y);
      // from the eye: x3dom's ray starts on the near plane, which the projection of a large
      // grid (WRF's hundreds of km seen from a few) can put kilometres off its line
      const eye = viewarea.getViewMatrix().inverse().e3();
      const stretch = exaggerate();
      const start = worldToGrid([eye.x, eye.y, eye.z], rotation, stretch);
      const direction = worldToGrid([ray.dir.x, ray.dir.y, ray.dir.z], rotation, stretch);
      const unit = direction.map((value) => value / Math.hypot(...direction));
      const picked = pickShape(x3dElement, x, y, (point) => worldToGrid(point, rotation, stretch));
      // how far along the ray the picked shape is: nothing behind it is seen
      const pickMetres = picked
        ? picked.position.reduce((sum, value, axis) => sum + (value - start[axis]) * unit[axis], 0)
        : Infinity;
      const frame = Math.min(frameUrls.length - 1, Math.floor(time.position));
      const march = await marchFrame(options, frame, start, unit, pickMetres);
      const found = await resultOf(options, { march, picked, frame, ray: { start, unit } });
      const result = found && {
        ...found,
        map: mapCoordinates(found.position, dataset.grid),
        frame,
        time: timeLabel(dataset.times[frame], dataset.startTime ?? null),
      };
      panel.last = result;
      byId('probe-result').replaceChildren(
        ...probeLines(result, dataset).map((line) =>
          Object.assign(document.createElement('div'), { textContent: line }),
        ),
      );
      await onProbe(result);
      return result;
    },
  };
  wireClicks(x3dElement, (x, y) => panel.probeAt(x, y));
  return panel;
}

/** The march of the ray through the frame's codes (probeRay), up to the picked shape. */
async function marchFrame({ dataset, frameUrls, editor, opacity }, frame, start, unit, maxMetres) {
  const table = editor.table;
  const factor = opacity();
  const march = (codes) =>
    probeRay(
      codes,
      dataset.grid,
      start,
      unit,
      (code) => Math.min(1, (table[4 * code + 3] / 255) * factor),
      { maxMetres },
    );
  // the voxels the ray crosses (a march that sees nothing), then the march over their codes
  const voxels = [];
  march((i, j, k) => (voxels.push([i, j, k]), 0));
  const codes = await frameVolume(frameUrls[frame], dataset.atlas, dataset.grid.dimensions, [
    { voxels },
  ]);
  return march(codes.code);
}

/**
 * What the user sees first: the volume where it is opaque enough, the ground (its street-level
 * air) in front of any shape, the picked building or section, the first voxel the ray crossed.
 */
async function resultOf(options, { march, picked, frame, ray }) {
  if (march?.rule === 'opacity' || (!picked && march?.rule === 'first'))
    return valued(options, 'volume', march.rule, march.voxel, march.position, frame);
  if (march?.rule === 'ground') return groundResult(options, march, frame);
  if (picked?.kind === 'section') return sectionResult(options, picked, frame, ray);
  if (picked?.kind === 'building')
    return { kind: 'building', id: picked.id, height: picked.height, position: picked.position };
  return null;
}

/** The lowest voxel with a value above where the ray meets the ground; else the ground itself. */
async function groundResult(options, { position, cell }, frame) {
  if (cell) {
    const column = await options.values.column(frame, ...cell);
    const k = column.findIndex((value) => !Number.isNaN(value));
    if (k >= 0) {
      const air = [position[0], position[1], layerCentre(options.dataset.grid, k)];
      return valued(options, 'volume', 'ground', [...cell, k], air, frame, column[k]);
    }
  }
  return { kind: 'ground', position };
}

/**
 * The section's value where the ray meets it: the value it drew there, interpolated between the
 * two layers (or cells) around its plane as the section is (sectionSample.js), from their exact
 * values. The point is the ray's crossing of the plane where the section drawn is known (the
 * pick's own point is only as exact as x3dom's pick buffer), else the pick's.
 */
async function sectionResult(options, picked, frame, { start, unit }) {
  const { grid } = options.dataset;
  const { horizontal, vertical } = options.sections;
  const axis =
    picked.section === 'horizontal'
      ? 2
      : (vertical?.axis ?? (byId('vsection-axis')?.value === 'y' ? 1 : 0));
  const plane = picked.section === 'horizontal' ? horizontal : vertical;
  const along =
    plane && Math.abs(unit[axis]) > 1e-9 ? (plane.metres - start[axis]) / unit[axis] : NaN;
  const position = along > 0 ? start.map((value, n) => value + unit[n] * along) : picked.position;
  const [nx, ny, nz] = grid.dimensions;
  const clamp = (value, count) => Math.min(count - 1, Math.max(0, Math.floor(value)));
  const [x, y, z] = position;
  const layer = Array.isArray(grid.levels) ? heightToLayer(grid.levels, z) : z / grid.spacing[2];
  const voxel = [clamp(x / grid.spacing[0], nx), clamp(y / grid.spacing[1], ny), clamp(layer, nz)];
  // the layer or cell the section drew (a point on a face between two is either's)
  if (plane) voxel[axis] = axis === 2 ? plane.layer : plane.cell;
  const facts = { section: picked.section, ...(axis === 2 ? {} : { axis }) };
  let value;
  if (plane?.sample) {
    const cell = (index) => options.values.voxel(frame, ...voxel.with(axis, index));
    const around = await Promise.all([cell(plane.sample.lower), cell(plane.sample.upper)]);
    value = sampleValue(...around, plane.sample);
  }
  return {
    ...(await valued(options, 'section', 'section', voxel, position, frame, value)),
    ...facts,
  };
}

/** A result with the variable's value at a voxel (read unless given). */
async function valued(options, kind, rule, voxel, position, frame, value) {
  const { dataset, variable, values } = options;
  return {
    kind,
    rule,
    variable,
    value: value ?? (await values.voxel(frame, ...voxel)),
    units: dataset.variables[variable].units ?? '',
    exact: values.exact,
    quantum: values.quantum,
    voxel,
    position,
  };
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
