// The camera: x3dom's mouse navigation plus the buttons (#navigation in the header of
// index.html: zoom, pan, reset to the overview, top view with north up), framed on the
// dataset's box. The address: `camera` (eye, target, up in the world frame).
import { Navigation } from '../navigation.js';
import { round } from '../addressKeys.js';
import { sceneBox } from '../../shared/sceneMarkup.js';
import { overviewViewpoint, geographicToWorld } from '../../shared/viewpoint.js';

/** The address's camera: { eye, target, up }, or null (the overview). */
const CAMERA_KEY = {
  name: 'camera',
  defaults: { camera: null },
  parse: parseCamera,
  format: ({ camera }) => (camera ? [['camera', cameraText(camera)]] : []),
};

/** A camera as the address writes it: eye, target and up, to 3 decimals. */
const cameraText = ({ eye, target, up }) =>
  [...eye, ...target, ...up].map((v) => round(v, 3)).join(',');

export const cameraPanel = {
  name: 'camera',
  keys: [CAMERA_KEY],
  /** @returns {Navigation} */
  mount({ dataset, scene, current, share }) {
    const box = sceneBox(dataset);
    const overview = overviewViewpoint(box.min, box.max, scene.width / scene.height);
    const corners = [geographicToWorld(box.min), geographicToWorld(box.max)];
    const navigation = new Navigation(scene.x3dElement, {
      home: { eye: overview.position, target: overview.centre, up: [0, 1, 0] },
      box: {
        min: [0, 1, 2].map((a) => Math.min(corners[0][a], corners[1][a])),
        max: [0, 1, 2].map((a) => Math.max(corners[0][a], corners[1][a])),
      },
      onChange: (camera) => {
        current.camera = camera;
        share();
      },
    });
    navigation.wireButtons(document.getElementById('navigation'));
    return navigation;
  },
};

function parseCamera(query, state, problems) {
  if (!query.has('camera')) return;
  const values = query.get('camera').split(',').map(Number);
  const camera = {
    eye: values.slice(0, 3),
    target: values.slice(3, 6),
    up: values.slice(6, 9),
  };
  if (values.length !== 9 || !values.every(Number.isFinite))
    problems.push(`camera= needs 9 numbers (eye, target, up); using the overview`);
  else if (!cameraLooks(camera))
    problems.push(
      'camera= has its eye on its target, or an up along the view (or none); using the overview',
    );
  else state.camera = camera;
}

/** Whether a camera can look: its eye off its target, and an up that is not along the view. */
function cameraLooks({ eye, target, up }) {
  const view = eye.map((e, n) => target[n] - e);
  const length = Math.hypot(...view);
  const upLength = Math.hypot(...up);
  if (!(length > 0) || !(upLength > 0)) return false;
  const cross = [
    view[1] * up[2] - view[2] * up[1],
    view[2] * up[0] - view[0] * up[2],
    view[0] * up[1] - view[1] * up[0],
  ];
  return Math.hypot(...cross) > 1e-6 * length * upLength;
}
