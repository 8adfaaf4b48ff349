// The camera: x3dom's mouse navigation plus the buttons (zoom, pan, reset to the overview, top
// view with north up), framed on the dataset's box.
import { Navigation } from '../navigation.js';
import { sceneBox } from '../../shared/sceneMarkup.js';
import { overviewViewpoint, geographicToWorld } from '../../shared/viewpoint.js';

/** @returns {Navigation} */
export function cameraPanel({ x3dElement, dataset, aspect, onChange }) {
  const box = sceneBox(dataset);
  const overview = overviewViewpoint(box.min, box.max, aspect);
  const corners = [geographicToWorld(box.min), geographicToWorld(box.max)];
  const navigation = new Navigation(x3dElement, {
    home: { eye: overview.position, target: overview.centre, up: [0, 1, 0] },
    box: {
      min: [0, 1, 2].map((a) => Math.min(corners[0][a], corners[1][a])),
      max: [0, 1, 2].map((a) => Math.max(corners[0][a], corners[1][a])),
    },
    onChange,
  });
  navigation.wireButtons(document.getElementById('navigation'));
  return navigation;
}
