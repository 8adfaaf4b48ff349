// The streamlines of VolumeData nodes styled by StreamLineFlowStyle: for the node's current frame
// (its wind atlas) the worker integrates the lines; they come back as a tube mesh that goes into
// the scene as an x3dom Shape beside the VolumeData (same frame), so x3dom draws it with the
// buildings in the opaque pass: the temperature volume in front veils it, and it hides what is
// behind it. A new frame or new options make new lines; a failure is a message, not silence.
import StreamlineWorker from './streamlineWorker.js?worker&inline';
import { imagePixels } from '../frames/imagePixels.js';
import { readPngText } from '../shared/pngText.js';

const round = (value) => Math.round(value * 1000) / 1000;

// lines kept per frame and options, so that playing back over frames already seen is immediate
const CACHED = 8;

const keyOf = (description, url = description.url) =>
  JSON.stringify([url, description.style, description.boxSize]);

export class StreamlineLayer {
  constructor(onError) {
    this.onError = onError;
    this.worker = null;
    this.states = new Map();
    this.requests = 0;
    this.cache = new Map();
    this.busy = false;
  }

  /** Keeps the lines of a streamline VolumeData current; cheap when nothing changed. */
  update(volume, description) {
    const key = keyOf(description);
    let state = this.states.get(volume);
    if (state?.key === key) return;
    if (!state) {
      state = { volume, shape: null };
      this.states.set(volume, state);
    }
    state.key = key;
    state.requested = performance.now();
    const id = ++this.requests;
    state.id = id;
    const cached = this.cache.get(key);
    (cached ? Promise.resolve(cached) : this.compute(description, id))
      .then((result) => {
        this.remember(key, result);
        if (state.id !== id) return; // a newer frame was asked for meanwhile
        this.show(state, result);
        volume._nameSpace.doc.needRender = true;
        const secondsToLines = (performance.now() - state.requested) / 1000;
        // reported once x3dom has taken the new shape in and drawn it (two frames on)
        requestAnimationFrame(() =>
          requestAnimationFrame(() => {
            if (state.id !== id) return;
            volume.streamlines = {
              lines: result.lines,
              range: result.range,
              seconds: result.seconds,
              secondsToLines,
              url: description.url,
            };
            volume._nameSpace.doc.needRender = true;
            // for pages that show the count or a legend: a "streamlines" event on the element
            volume._xmlNode?.dispatchEvent(
              new CustomEvent('streamlines', { detail: volume.streamlines }),
            );
          }),
        );
        this.prefetch(description);
      })
      .catch((error) => {
        if (state.id === id && error.message !== 'superseded') this.onError(error.message);
      });
  }

  remember(key, result) {
    this.cache.delete(key);
    this.cache.set(key, result);
    while (this.cache.size > CACHED) this.cache.delete(this.cache.keys().next().value);
  }

  /** The next frame's lines while the worker is idle, so that playback finds them ready. */
  prefetch(description) {
    const url = description.nextUrl;
    if (!url || url === description.url || this.busy) return;
    const key = keyOf(description, url);
    if (this.cache.has(key)) return;
    this.compute({ ...description, url }, null)
      .then((result) => this.remember(key, result))
      .catch(() => {}); // a frame that fails says so when it is shown
  }

  /**
   * Lines for a description; `id` pairs the worker's answer with this request (null for a
   * prefetch, which gives way to any request for the frame shown).
   */
  async compute(description, id) {
    if (!description.url) throw new Error('a StreamLineFlowStyle VolumeData has no voxels');
    const response = await fetch(description.url);
    if (!response.ok)
      throw new Error(`cannot load the wind atlas ${description.url} (HTTP ${response.status})`);
    const bytes = await response.arrayBuffer();
    const text = readPngText(bytes);
    const variable = text['canyon:variable'] ? JSON.parse(text['canyon:variable']) : null;
    const layout = text['canyon:atlas'] ? JSON.parse(text['canyon:atlas']) : null;
    const given = description.atlas;
    const atlas =
      given.numberOfSlices > 0 && given.slicesOverX > 0 ? { ...layout, ...given } : layout;
    if (!atlas)
      throw new Error(
        `${description.url}: the atlas layout is unknown: give numberOfSlices, slicesOverX and slicesOverY`,
      );
    if (!variable || variable.kind !== 'vector')
      throw new Error(
        `${description.url} is not a wind (vector) atlas${variable ? ` but the ${variable.kind} ${variable.name}` : ''}: StreamLineFlowStyle needs the rgb8 wind of npm run convert --wind`,
      );
    const image = await imagePixels(new Blob([bytes]));
    const complete = {
      ...atlas,
      width: image.width,
      height: image.height,
      tileWidth: image.width / atlas.slicesOverX,
      tileHeight: image.height / atlas.slicesOverY,
    };
    if (id !== null && id !== this.requests) throw new Error('superseded'); // a newer one came
    if (id === null && this.busy) throw new Error('superseded');
    // a request still integrating is for a frame no longer wanted (or a prefetch): drop it
    if (this.busy) {
      this.worker.terminate();
      this.worker = null;
    }
    this.worker ??= new StreamlineWorker();
    this.busy = true;
    return new Promise((resolve, reject) => {
      const listener = ({ data }) => {
        if (data.id !== id) return;
        this.worker.removeEventListener('message', listener);
        this.busy = false;
        if (data.error) reject(new Error(data.error));
        else resolve(data);
      };
      this.worker.addEventListener('message', listener);
      this.worker.postMessage(
        {
          id,
          rgba: image.data,
          layout: complete,
          range: variable.range,
          spacing: variable.spacing,
          boxSize: description.boxSize,
          levels: description.levels,
          options: description.style.options,
          lineWidth: description.style.lineWidth,
          source: description.url,
        },
        [image.data.buffer],
      );
    });
  }

  /** Puts the meshes into the scene beside the VolumeData (replacing the lines shown before). */
  show(state, { meshes }) {
    const element = state.volume._xmlNode;
    const join = (array) => Array.from(array, round).join(' ');
    const group = document.createElement('group');
    group.className = 'canyon-streamlines';
    group.innerHTML = meshes
      .map(
        (mesh) =>
          `<shape><appearance><material diffuseColor="1 1 1" specularColor="0.2 0.2 0.2"></material></appearance><indexedtriangleset solid="false" normalPerVertex="true" colorPerVertex="true" index="${mesh.indices.join(' ')}"><coordinate point="${join(mesh.positions)}"></coordinate><normal vector="${join(mesh.normals)}"></normal><color color="${join(mesh.colours)}"></color></indexedtriangleset></shape>`,
      )
      .join('');
    if (state.shape?.isConnected) state.shape.replaceWith(group);
    else element.after(group);
    state.shape = group;
  }

  /** Removes the lines of volumes no longer drawn. */
  retain(volumes) {
    for (const [volume, state] of this.states) {
      if (volumes.has(volume)) continue;
      state.shape?.remove();
      this.states.delete(volume);
    }
  }
}
