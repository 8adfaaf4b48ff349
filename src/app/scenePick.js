// What x3dom's pick finds under a pixel of the 3D view, told apart by where its Shape stands:
// a building (a Shape of an inlined buildings file, `#buildings` or a scenario's `#buildings-b`,
// or one carrying buildings.x3d's `canyon:buildings` metadata), with its id and height from that
// metadata (the triangle hit, found by the pick point, tells which building of the Shape); or a
// section plane (the Shape sectionPanel.js puts in `#section`, the horizontal one, or
// `#vsection`, the vertical one). Any other Shape (none today: the pin markers are not pickable)
// is no hit. The volume is no Shape, and is never picked.

const SECTIONS = { section: 'horizontal', vsection: 'vertical' };
const BUILDINGS = ['buildings', 'buildings-b'];

/**
 * @param {HTMLElement} x3dElement the scene's <x3d>
 * @param {number} x @param {number} y the pixel (canvas pixels)
 * @param {(point: number[]) => number[]} toGrid world coordinates to grid metres
 * @returns {{ kind: 'building', position: number[], id: string | null, height: number | null }
 *   | { kind: 'section', position: number[], section: 'horizontal' | 'vertical' } | null}
 *   position: the point hit, grid metres
 */
export function pickShape(x3dElement, x, y, toGrid) {
  const pick = x3dElement.runtime.shootRay(x, y);
  let shape = pick.pickObject;
  while (shape && shape.nodeName?.toLowerCase() !== 'shape') shape = shape.parentNode;
  if (!pick.pickPosition || !shape) return null;
  const position = toGrid([pick.pickPosition.x, pick.pickPosition.y, pick.pickPosition.z]);
  const section = Object.keys(SECTIONS).find((id) => document.getElementById(id)?.contains(shape));
  if (section) return { kind: 'section', position, section: SECTIONS[section] };
  if (!isBuilding(shape)) return null;
  return { kind: 'building', position, ...buildingAt(shape, position) };
}

/** Whether a Shape is one of the buildings': in their inline, or with their metadata. */
function isBuilding(shape) {
  if (BUILDINGS.some((id) => document.getElementById(id)?.contains(shape))) return true;
  // (by name whatever its case: inlined X3D is XML)
  return [...shape.querySelectorAll('[name="canyon:buildings"]')].some(
    (set) => set.nodeName.toLowerCase() === 'metadataset',
  );
}

/** The id and height of the building of a Shape at a point (null where it has no metadata). */
function buildingAt(shape, point) {
  const metadata = (name) => shape.querySelector(`[name="${name}"]`)?.getAttribute('value') ?? '';
  const ids = [...metadata('id').matchAll(/"([^"]*)"/g)].map((match) => match[1]);
  if (ids.length === 0) return { id: null, height: null };
  const heights = metadata('height').trim().split(/\s+/).map(Number);
  const firsts = metadata('firstTriangle').trim().split(/\s+/).map(Number);
  const triangle = nearestTriangle(shape, point);
  let n = 0;
  while (n + 1 < firsts.length && firsts[n + 1] <= triangle) n++;
  return { id: ids[n], height: Number.isFinite(heights[n]) ? heights[n] : null };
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
