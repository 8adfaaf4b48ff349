// Map furniture over the 3D view (a canvas over #view, not in the X3D scene, so it stays the
// same size and upright whatever the camera does): a scale bar in metres at the view's centre
// (scaleBar.js), a north arrow that turns with the camera (northArrow.js), the frame's time in
// UTC when the dataset has a startTime, and the vertical exaggeration when there is one ("z × 10",
// in amber: the picture's heights are not its widths). It follows the camera, the time and the
// exaggeration (the camera panel's) as they change, and draws the same on a figure (`draw`, the
// export's). Its canvas says what it shows in its aria-label and data- attributes.
import { metresPerPixel, scaleBar } from '../scaleBar.js';
import { northAngle } from '../northArrow.js';
import { drawFurniture } from '../furnitureDrawing.js';
import { timeLabel } from '../timeLabel.js';

const byId = (id) => document.getElementById(id);
/** The scale bar's longest, in CSS pixels. */
const BAR_PIXELS = 120;

export const furniturePanel = {
  name: 'furniture',
  keys: [],
  /** @returns {Promise<{ draw(context: CanvasRenderingContext2D, width: number, height: number, scale: number): void, shown: object }>} */
  async mount({ dataset, panels, current }) {
    await import('./furniturePanel.css');
    const navigation = panels.camera;
    const time = panels.time;
    /** What the furniture shows now, for a drawing `width` × `height` at `scale` pixels per CSS pixel. */
    const furniture = (width, height, scale) => {
      const camera = navigation.camera();
      const fieldOfView = navigation.viewpoint._vf.fieldOfView;
      const metres = metresPerPixel(camera, fieldOfView, width, height) * scale;
      const lines = [];
      if (dataset.startTime)
        lines.push({
          text: `${timeLabel(timeAt(dataset.times, time.position), dataset.startTime)} UTC`,
        });
      if (current.exaggerate !== 1) lines.push({ text: `z × ${current.exaggerate}`, warn: true });
      return { bar: scaleBar(metres, BAR_PIXELS), north: northAngle(camera), lines };
    };
    const overlay = mountOverlay(furniture);
    return {
      draw(context, width, height, scale) {
        drawFurniture(context, furniture(width, height, scale), width, height, scale);
      },
      get shown() {
        return overlay.shown;
      },
    };
  },
};

/** The simulation time at a frame position, between two frames' times when it is fractional. */
function timeAt(times, position) {
  const before = Math.max(0, Math.min(times.length - 1, Math.floor(position)));
  const after = Math.min(times.length - 1, before + 1);
  return times[before] + (position - before) * (times[after] - times[before]);
}

/**
 * The canvas over #view, drawn again whenever what it shows or the view's size changes (checked
 * once a frame: x3dom's own navigation moves the camera without telling anyone).
 */
function mountOverlay(furniture) {
  const view = byId('view');
  const canvas = Object.assign(document.createElement('canvas'), { id: 'furniture' });
  canvas.setAttribute('role', 'img');
  view.appendChild(canvas);
  const overlay = { shown: null };
  let drawn = '';
  const redraw = () => {
    const scale = window.devicePixelRatio || 1;
    const [width, height] = [view.clientWidth, view.clientHeight].map((v) => Math.round(v * scale));
    const shown = furniture(width, height, scale);
    const key = JSON.stringify([width, height, shown]);
    if (key !== drawn) {
      drawn = key;
      Object.assign(canvas, { width, height });
      drawFurniture(canvas.getContext('2d'), shown, width, height, scale);
      describe(canvas, shown);
      overlay.shown = shown;
    }
    requestAnimationFrame(redraw);
  };
  redraw();
  return overlay;
}

/** The canvas's words for what it shows: its aria-label and data-scale, data-north (degrees). */
function describe(canvas, { bar, north, lines }) {
  const degrees = Math.round((north * 180) / Math.PI);
  canvas.dataset.scale = bar?.label ?? '';
  canvas.dataset.north = String(degrees);
  canvas.setAttribute(
    'aria-label',
    [bar && `scale bar ${bar.label}`, `north ${degrees}° from up`, ...lines.map((l) => l.text)]
      .filter(Boolean)
      .join(', '),
  );
}
