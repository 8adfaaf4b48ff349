// The part of a dataset's box its first view frames. An urban run keeps far more air over the
// city than the city takes (PALM's test district: four blocks up to 40 m under a 122 m box, so
// that its top boundary leaves the flow alone), and a view of the whole box shows the blocks
// small under empty air. What matters is the buildings and the air about them: the wakes behind
// them (a few building heights long) and the shear layer over the roofs (up to about twice
// their height). Pure: it runs in Node and in the page.
import { fromGridFrame } from './gridRotation.js';
import { levelFaces } from './levels.js';

/** How high the region reaches, in heights of the tallest building. */
const AIR_OVER_ROOFS = 2;
/** The least the region keeps of the box's bottom, in layers: the street-level air. */
const LOWEST_LAYERS = 3;
/**
 * A region this close to the box along every axis is the box: so little nearer a view is not
 * worth leaving the rest of the data out of it (the sample district keeps its whole box).
 */
const MOST_OF_THE_BOX = 0.75;

/**
 * The region a first view frames, in the map frame of `box` (east, north, up from the grid
 * origin, metres): the buildings' extent (dataset.buildingsExtent, grid frame, turned onto the
 * map by grid.rotation) widened on each side by the tallest building's height, and the air from
 * the box's bottom up to twice that height (at least its lowest layers), all inside the box. The
 * whole box where the dataset has no buildings, or where the region would be most of the box.
 * @param {{ min: number[], max: number[] }} box the dataset's map-frame box (sceneMarkup's sceneBox)
 * @param {{ grid: object, buildingsExtent?: number[] }} dataset dataset.json
 * @returns {{ min: number[], max: number[] }} the region, map frame
 */
export function framedRegion(box, dataset) {
  const extent = dataset.buildingsExtent;
  if (!Array.isArray(extent) || extent.length !== 6 || !extent.every(Number.isFinite)) return box;
  const [x0, y0, , x1, y1, roof] = extent;
  const tallest = Math.max(0, roof - box.min[2]);
  const rotation = dataset.grid.rotation ?? 0;
  const corners = [
    [x0, y0],
    [x1, y0],
    [x0, y1],
    [x1, y1],
  ].map((corner) => fromGridFrame(corner, rotation));
  const low = [0, 1].map((a) => Math.min(...corners.map((corner) => corner[a])) - tallest);
  const high = [0, 1].map((a) => Math.max(...corners.map((corner) => corner[a])) + tallest);
  const top = Math.max(AIR_OVER_ROOFS * tallest, lowestLayers(dataset.grid));
  const region = {
    min: [...low.map((v, a) => Math.max(v, box.min[a])), box.min[2]],
    max: [...high.map((v, a) => Math.min(v, box.max[a])), Math.min(box.max[2], box.min[2] + top)],
  };
  const share = [0, 1, 2].map(
    (a) => (region.max[a] - region.min[a]) / (box.max[a] - box.min[a] || 1),
  );
  // buildings off the grid leave nothing to frame
  if (share.some((value) => !(value > 0))) return box;
  return share.every((value) => value >= MOST_OF_THE_BOX) ? box : region;
}

/** The height of a grid's lowest layers' top face, metres above its bottom. */
function lowestLayers(grid) {
  const layers = Math.min(LOWEST_LAYERS, grid.dimensions[2]);
  return Array.isArray(grid.levels) ? levelFaces(grid.levels)[layers] : layers * grid.spacing[2];
}
