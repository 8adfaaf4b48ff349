// Movies for papers: "Record" renders the playback frame by frame (not a real-time capture, so a
// slow GPU still gives a smooth movie: each picture is drawn, its wind lines in, before the next)
// and encodes it with WebCodecs (VP8) into a WebM file (webm-muxer), with a progress bar and a
// cancel. "Steps per frame" above 1 blends between the model's outputs as smooth playback does.
// The camera may orbit the district once over the movie (a turn about the vertical through the
// point it looks at), and is put back where it was afterwards.
import { Muxer, ArrayBufferTarget } from 'webm-muxer';
import { orbit } from '../cameraMoves.js';

const byId = (id) => document.getElementById(id);
const FRAME_RATE = 10;
// its row, in the figure's fieldset (exportPanel.js)
const MARKUP = `<div class="row">
  <label>steps per frame
    <select id="record-steps">
      <option value="1">1</option>
      <option value="4" selected>4 (smooth)</option>
      <option value="8">8</option>
    </select></label>
  <label>camera
    <select id="record-camera">
      <option value="still" selected>still</option>
      <option value="orbit">orbit once</option>
    </select></label>
  <button id="record">Record movie</button>
  <progress id="record-progress" hidden></progress>
  <span id="record-status"></span>
</div>`;

export const recordPanel = {
  name: 'record',
  keys: [],
  /** @returns {{ record(steps: number, onProgress?: (done: number, total: number) => void, path?: 'still' | 'orbit'): Promise<Blob>, cancel(): void }} */
  mount({ dataset, variable, second, frameUrls, scene, panels }) {
    byId('figure').insertAdjacentHTML('beforeend', MARKUP);
    return movies({
      x3dElement: scene.x3dElement,
      volume: scene.volume,
      wind: scene.wind,
      frames: frameUrls.length,
      show: (position) => panels.time.seek(position),
      navigation: panels.camera,
      name: () => `${dataset.name ?? 'Canyon'}-${variable}${second ? `-${second}` : ''}`,
    });
  },
};

/**
 * @param {object} options x3dElement, volume (its node), wind (its element, or null), frames
 *   (how many the dataset has), show(position) (puts the view at a fractional frame), navigation
 *   (the camera), name
 * @returns {{ record(steps: number, onProgress?: (done: number, total: number) => void, path?: 'still' | 'orbit'): Promise<Blob>, cancel(): void }}
 */
function movies({ x3dElement, volume, wind, frames, show, navigation, name }) {
  let cancelled = false;
  const panel = {
    /**
     * The movie of every frame, `steps` pictures per frame (the last frame once), the camera
     * still or orbiting once.
     */
    async record(steps, onProgress = () => {}, path = 'still') {
      const start = navigation.camera();
      try {
        return await movie(steps, onProgress, path === 'orbit' ? start : null);
      } finally {
        if (path === 'orbit') navigation.setCamera(start);
      }
    },
    cancel() {
      cancelled = true;
    },
  };
  /** The movie's pictures encoded; `orbiting` is the camera to turn once over them, or null. */
  async function movie(steps, onProgress, orbiting) {
    cancelled = false;
    const canvas = x3dElement.querySelector('canvas');
    // VP8 wants even sizes: the picture is the view's, less a pixel where odd
    const [width, height] = [canvas.width & ~1, canvas.height & ~1];
    const target = new ArrayBufferTarget();
    const muxer = new Muxer({
      target,
      video: { codec: 'V_VP8', width, height, frameRate: FRAME_RATE },
    });
    let failure = null;
    const encoder = new VideoEncoder({
      output: (chunk, meta) => muxer.addVideoChunk(chunk, meta),
      error: (error) => (failure = error),
    });
    encoder.configure({ codec: 'vp8', width, height, bitrate: 8e6, framerate: FRAME_RATE });
    const copy = new OffscreenCanvas(width, height);
    const context = copy.getContext('2d');
    const positions = [];
    for (let t = 0; t < frames - 1; t++)
      for (let s = 0; s < steps; s++) positions.push(t + s / steps);
    positions.push(frames - 1);
    for (const [n, position] of positions.entries()) {
      if (cancelled) throw new Error('recording cancelled');
      if (failure) throw failure;
      show(position);
      if (orbiting) navigation.setCamera(orbit(orbiting, (2 * Math.PI * n) / positions.length));
      await pictureReady(x3dElement, volume, wind);
      context.drawImage(canvas, 0, 0, width, height, 0, 0, width, height);
      const frame = new VideoFrame(copy, { timestamp: (n * 1e6) / FRAME_RATE });
      encoder.encode(frame, { keyFrame: n % 30 === 0 });
      frame.close();
      onProgress(n + 1, positions.length);
    }
    await encoder.flush();
    encoder.close();
    muxer.finalize();
    return new Blob([target.buffer], { type: 'video/webm' });
  }
  wireButtons(panel, name);
  return panel;
}

/** Resolves once the view has drawn the picture asked for: the volume twice, the lines in. */
async function pictureReady(x3dElement, volume, wind) {
  const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
  const drawn = volume.drawStats?.draws ?? 0;
  for (let n = 0; n < 600 && (volume.drawStats?.draws ?? 0) < drawn + 2; n++) {
    x3dElement.runtime.canvas.doc.needRender = true;
    await frame();
  }
  const node = wind?.getAttribute('render') === 'false' ? null : wind?._x3domNode;
  for (let n = 0; node && n < 600 && node.streamlines?.url !== node.describeVolume().url; n++)
    await frame();
  x3dElement.runtime.canvas.doc.needRender = true;
  await frame();
}

function wireButtons(panel, name) {
  const button = byId('record');
  const progress = byId('record-progress');
  let recording = false;
  button.addEventListener('click', async () => {
    if (recording) {
      panel.cancel();
      return;
    }
    recording = true;
    button.textContent = 'Cancel';
    progress.hidden = false;
    try {
      const movie = await panel.record(
        Number(byId('record-steps').value),
        (done, total) => {
          progress.max = total;
          progress.value = done;
        },
        byId('record-camera').value,
      );
      const link = document.createElement('a');
      link.href = URL.createObjectURL(movie);
      link.download = `${name().replace(/[^\w.-]+/g, '_')}.webm`;
      link.click();
      setTimeout(() => URL.revokeObjectURL(link.href), 1000);
    } catch (error) {
      byId('record-status').textContent = error.message;
    } finally {
      recording = false;
      button.textContent = 'Record movie';
      progress.hidden = true;
    }
  });
}
