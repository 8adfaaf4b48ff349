// Dragging the section planes in the 3D view with the mouse (the section panel's planes): the
// pointer's ray in grid metres, the plane it presses, and where along that plane's axis the ray
// passes as the pointer moves.
import { worldToGrid } from '../shared/gridRotation.js';

/**
 * Drags the section planes: a left press on a shown plane (not behind a building; Shift, Ctrl or
 * Alt leave the press to x3dom's navigation) moves it along its axis, to the point of the axis
 * nearest the pointer's ray (the ray met with the plane through the axis facing the camera), so
 * the plane stays under the pointer whatever the view. x3dom's left drag is off meanwhile (its
 * canvas's disableLeftDrag, which its mousemove reads), so the camera stays put; the press and
 * release still reach x3dom and the probe, which takes a release that moved as no click.
 */
export function wireDrag(x3dElement, { rotation, planes, onMove, onDragging }) {
  const canvas = x3dElement.querySelector('canvas');
  const x3domCanvas = x3dElement.runtime.canvas;
  let drag = null;
  let hovering = false;
  const rayAt = (event) => {
    const box = canvas.getBoundingClientRect();
    const scale = canvas.width / box.width;
    const [x, y] = [(event.clientX - box.left) * scale, (event.clientY - box.top) * scale];
    const ray = x3dElement.runtime.canvas.doc._viewarea.calcViewRay(x, y);
    return {
      pixel: [x, y],
      start: worldToGrid([ray.pos.x, ray.pos.y, ray.pos.z], rotation),
      direction: worldToGrid([ray.dir.x, ray.dir.y, ray.dir.z], rotation),
    };
  };
  canvas.addEventListener('mousedown', (event) => {
    if (event.button !== 0 || event.shiftKey || event.ctrlKey || event.altKey) return;
    const ray = rayAt(event);
    const hit = nearestPlane(ray, planes());
    if (!hit || hiddenThere(x3dElement, ray.pixel, hit.node)) return;
    drag = { ...hit, disabled: x3domCanvas.disableLeftDrag };
    x3domCanvas.disableLeftDrag = true;
    onDragging(true);
  });
  // (x3dom stops its canvas's mouse events from bubbling: these listen on the way down)
  window.addEventListener(
    'mousemove',
    (event) => {
      if (!drag) {
        // over a plane, the cursor says it can be moved (set on a change only: x3dom sets it too)
        const over =
          event.target === canvas &&
          event.buttons === 0 &&
          nearestPlane(rayAt(event), planes()) !== null;
        if (over !== hovering) canvas.style.cursor = over ? 'move' : '';
        hovering = over;
        return;
      }
      const metres = alongAxis(rayAt(event), drag);
      if (metres !== null) onMove(drag.plane, metres);
    },
    true,
  );
  window.addEventListener(
    'mouseup',
    () => {
      if (!drag) return;
      x3domCanvas.disableLeftDrag = drag.disabled;
      drag = null;
      onDragging(false);
    },
    true,
  );
}

/** The nearest shown plane the ray meets within its box: { plane, node, axis, point, distance }. */
function nearestPlane({ start, direction }, planes) {
  let best = null;
  planes.forEach((plane, n) => {
    if (!plane || Math.abs(direction[plane.axis]) < 1e-12) return;
    const distance = (plane.metres - start[plane.axis]) / direction[plane.axis];
    if (distance <= 0 || (best && distance >= best.distance)) return;
    const point = start.map((value, a) => value + distance * direction[a]);
    const inside = point.every(
      (value, a) =>
        a === plane.axis ||
        (value >= plane.extent[a][0] - 1e-6 && value <= plane.extent[a][1] + 1e-6),
    );
    if (inside) best = { plane: n, node: plane.node, axis: plane.axis, point, distance };
  });
  return best;
}

/**
 * Where along the drag's axis (the line through the pressed point) the ray passes nearest: the
 * ray met with the plane that holds the axis and faces the camera, or null when the ray runs
 * along the axis.
 */
function alongAxis({ start, direction }, { axis, point }) {
  // the plane's normal: the ray's direction less its part along the axis
  const normal = direction.map((value, a) => (a === axis ? 0 : value));
  const facing = normal.reduce((sum, value) => sum + value * value, 0);
  if (facing < 1e-6 * direction.reduce((sum, value) => sum + value * value, 0)) return null;
  const distance =
    normal.reduce((sum, value, a) => sum + (point[a] - start[a]) * value, 0) / facing;
  return start[axis] + distance * direction[axis];
}

/**
 * Whether a building (or any other shape) hides the plane under the pointer: x3dom's pick there,
 * the nearest shape (the planes are shapes, the volume is not), is not the plane.
 */
function hiddenThere(x3dElement, [x, y], plane) {
  const { pickObject } = x3dElement.runtime.shootRay(x, y);
  return Boolean(pickObject) && !plane.contains(pickObject);
}
