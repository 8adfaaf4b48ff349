// The camera: x3dom's mouse navigation plus the buttons (#navigation in the header of
// index.html: zoom, pan, reset to the overview, top view with north up), framed on the
// buildings and the air about them (datasetOverview's 'region', as the scene's first view), and
// the vertical exaggeration's input, which this panel adds to that toolbar. The address:
// `camera` (eye, target, up in the world frame) and `exaggerate` (verticalExaggeration.js).
import { Navigation } from '../navigation.js';
import { round } from '../addressKeys.js';
import { datasetOverview } from '../../shared/sceneMarkup.js';
import {
  EXAGGERATE_KEY,
  EXAGGERATION_LIMITS,
  exaggerationOf,
  restretchCamera,
} from '../verticalExaggeration.js';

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
  keys: [CAMERA_KEY, EXAGGERATE_KEY],
  /** @returns {Promise<Navigation>} */
  async mount({ dataset, scene, current, share }) {
    await import('./cameraPanel.css');
    const overview = (exaggerate) =>
      datasetOverview(dataset, scene.width / scene.height, { framing: 'region', exaggerate });
    const navigation = new Navigation(scene.x3dElement, {
      ...homeAndBox(overview(current.exaggerate)),
      onChange: (camera) => {
        current.camera = camera;
        share();
      },
    });
    const toolbar = document.getElementById('navigation');
    navigation.wireButtons(toolbar);
    wireExaggeration(toolbar, current.exaggerate, (exaggerate) => {
      const before = current.exaggerate;
      current.exaggerate = exaggerate;
      stretch(scene.x3dElement, navigation, overview(exaggerate), before, exaggerate);
      share();
    });
    return navigation;
  },
};

/** The Navigation's home (the overview camera) and box (the top view's) of an overview. */
function homeAndBox(overview) {
  return {
    home: { eye: overview.position, target: overview.centre, up: [0, 1, 0] },
    box: overview.frames,
  };
}

/** The exaggeration's input, added to the toolbar: `onChange(factor)` when it is changed. */
function wireExaggeration(toolbar, exaggerate, onChange) {
  const { min, max } = EXAGGERATION_LIMITS;
  toolbar.insertAdjacentHTML(
    'beforeend',
    `<label id="exaggerate-row" title="vertical exaggeration: the heights drawn this many times their width's scale">z ×
      <input id="exaggerate" type="number" min="${min}" max="${max}" step="1" value="${exaggerate}"
        aria-label="vertical exaggeration" /></label>`,
  );
  const input = document.getElementById('exaggerate');
  input.addEventListener('change', () => {
    const value = exaggerationOf(input.value);
    input.value = String(value);
    onChange(value);
  });
}

/**
 * The scene's heights stretched from `before` to `after` times: the grid frame's scale, the
 * viewpoint's near and far planes, the navigation's overview and top-view box, and the camera,
 * kept on the same place of the data (or on the new overview when it was on the old one).
 */
function stretch(x3dElement, navigation, overview, before, after) {
  if (before === after) return;
  x3dElement.querySelector('#grid-frame').setAttribute('scale', `1 1 ${after}`);
  const viewpoint = x3dElement.querySelector('viewpoint');
  viewpoint.setAttribute('zNear', String(overview.zNear));
  viewpoint.setAttribute('zFar', String(overview.zFar));
  const camera = navigation.camera();
  const wasHome =
    Math.hypot(...camera.eye.map((v, a) => v - navigation.home.eye[a])) <
    1e-3 * Math.hypot(...navigation.home.eye.map((v, a) => v - navigation.home.target[a]));
  Object.assign(navigation, homeAndBox(overview));
  navigation.setCamera(wasHome ? navigation.home : restretchCamera(camera, before, after));
}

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
