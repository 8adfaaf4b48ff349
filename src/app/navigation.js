// The camera in x3dom terms: reads the current view (mouse navigation included) as a plain
// { eye, target, up } camera, applies one, and wires the navigation buttons (zoom, pan, reset,
// top view) to the moves of cameraMoves.js.
import { pan, topView, zoom, cameraFromMatrix } from './cameraMoves.js';

export class Navigation {
  /**
   * @param {HTMLElement} x3dElement the <x3d> element (its runtime is ready)
   * @param {object} options home (the overview camera), box ({ min, max } in the world), onChange
   */
  constructor(x3dElement, { home, box, onChange }) {
    this.x3dom = globalThis.x3dom;
    this.element = x3dElement;
    this.home = home;
    this.box = box;
    this.onChange = onChange;
    const canvas = x3dElement.querySelector('canvas');
    // a drag or a wheel turn of x3dom's own navigation: report the new camera when it settles
    for (const kind of ['mouseup', 'wheel', 'touchend'])
      canvas.addEventListener(kind, () => setTimeout(() => this.onChange?.(this.camera()), 50));
  }

  get viewarea() {
    return this.element.runtime.canvas.doc._viewarea;
  }

  get viewpoint() {
    return this.viewarea._scene.getViewpoint();
  }

  /** The camera now. */
  camera() {
    const matrix = this.viewarea.getViewMatrix().inverse();
    const eye = matrix.e3();
    const centre = this.viewpoint.getCenterOfRotation();
    return cameraFromMatrix(matrix.toGL(), eye.subtract(centre).length());
  }

  /** Moves the camera (at once) and rotates about its target from then on. */
  setCamera({ eye, target, up }) {
    const F = this.x3dom.fields;
    const vector = (v) => new F.SFVec3f(...v);
    const view = F.SFMatrix4f.lookAt(vector(eye), vector(target), vector(up)).inverse();
    this.viewpoint._vf.centerOfRotation = vector(target);
    this.viewarea.animateTo(view, this.viewpoint, 0);
    this.element.runtime.canvas.doc.needRender = true;
    this.onChange?.(this.camera());
  }

  zoom(factor) {
    this.setCamera(zoom(this.camera(), factor));
  }

  pan(dx, dy) {
    this.setCamera(pan(this.camera(), dx, dy));
  }

  reset() {
    this.setCamera(this.home);
  }

  top() {
    const aspect = this.element.clientWidth / Math.max(1, this.element.clientHeight);
    this.setCamera(topView(this.box.min, this.box.max, this.viewpoint._vf.fieldOfView, aspect));
  }

  /** Buttons with data-nav="in|out|left|right|up|down|reset|top" inside `root`. */
  wireButtons(root) {
    const actions = {
      in: () => this.zoom(0.8),
      out: () => this.zoom(1.25),
      left: () => this.pan(-0.1, 0),
      right: () => this.pan(0.1, 0),
      up: () => this.pan(0, 0.1),
      down: () => this.pan(0, -0.1),
      reset: () => this.reset(),
      top: () => this.top(),
    };
    for (const button of root.querySelectorAll('[data-nav]'))
      button.addEventListener('click', () => actions[button.dataset.nav]());
  }
}
