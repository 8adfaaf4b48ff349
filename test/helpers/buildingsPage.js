// A plain x3dom page showing a dataset's buildings.x3d from an oblique overview. Frustum
// culling is off: x3dom 1.8.3 culls an Inline's shapes under a rotated Transform wrongly (they
// vanish when the camera is close).
import { GEOGRAPHIC_ROTATION, overviewViewpoint } from '../../src/shared/viewpoint.js';

/**
 * The box to look at: the whole extent of a small town, else the densest 240 m square (3 × 3
 * cells of 80 m; some test files are random subsets scattered over a whole city).
 */
function focus(dataset, x3d) {
  const [x0, y0, z0, x1, y1, z1] = dataset.buildingsExtent;
  const size = Math.max(x1 - x0, y1 - y0);
  if (size <= 150)
    return [
      [x0, y0, z0],
      [x1, y1, z1],
    ];
  const cell = 80;
  const counts = new Map();
  const points = [...x3d.matchAll(/<Coordinate point='([^']*)'/g)].flatMap((m) =>
    m[1].split(' ').map(Number),
  );
  for (let n = 0; n < points.length; n += 3) {
    const key = `${Math.floor(points[n] / cell)},${Math.floor(points[n + 1] / cell)}`;
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const [cx, cy] = [...counts.entries()]
    .sort((a, b) => b[1] - a[1])[0][0]
    .split(',')
    .map(Number);
  const box = [
    [Infinity, Infinity, Infinity],
    [-Infinity, -Infinity, -Infinity],
  ];
  for (let n = 0; n < points.length; n += 3) {
    if (
      Math.abs(Math.floor(points[n] / cell) - cx) > 1 ||
      Math.abs(Math.floor(points[n + 1] / cell) - cy) > 1
    )
      continue;
    for (let axis = 0; axis < 3; axis++) {
      box[0][axis] = Math.min(box[0][axis], points[n + axis]);
      box[1][axis] = Math.max(box[1][axis], points[n + axis]);
    }
  }
  return box;
}

export function buildingsPage(dataset, x3d, { width, height, background }) {
  const [[x0, y0, z0], [x1, y1, z1]] = focus(dataset, x3d);
  const view = overviewViewpoint([x0, y0, z0], [x1, y1, z1], width / height, 30, 40);
  const far = view.distance * 4;
  return `<!doctype html><html><head><meta charset="utf-8">
<script src="/x3dom/x3dom.js"></script><link rel="stylesheet" href="/x3dom/x3dom.css">
<style>body{margin:0} x3d{display:block;border:0}</style></head><body>
<x3d id="scene" width="${width}px" height="${height}px" showStat="false" showLog="false" showProgress="false"><scene>
<environment frustumCulling="false"></environment>
<background skyColor="${background.map((c) => c / 255).join(' ')}"></background>
<navigationInfo headlight="false" type='"EXAMINE"'></navigationInfo>
<directionalLight direction="-0.5 -0.8 -0.3" intensity="0.9"></directionalLight>
<directionalLight direction="0.6 -0.4 0.7" intensity="0.35"></directionalLight>
<viewpoint position="${view.position.join(' ')}" orientation="${view.orientation.join(' ')}" fieldOfView="${view.fieldOfView}" zNear="${view.distance / 100}" zFar="${far}" centerOfRotation="${view.centre.join(' ')}"></viewpoint>
<transform rotation="${GEOGRAPHIC_ROTATION.join(' ')}"><inline id="buildings" url="/data/buildings.x3d" onload="window.buildingsLoaded = true"></inline></transform>
</scene></x3d></body></html>`;
}
