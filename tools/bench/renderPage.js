// The render benchmark's page: one frame of a dataset (?dataset=URL) with the standard bench
// view and transfer function of ../shared/bench/peers (the vtk.js peer draws the same), its
// buildings when ?buildings=1, at ?w × ?h; with ?preset=URL an 18-point preset instead (the
// golden images use it for the seed paper's own function). ?style= opacity (the default), shaded,
// mip or iso draws the volume as the viewer does (src/shared/viewStyles.js: each a composition
// around the one opacity map, id `style`, that gets the function); ?iso= is the isosurface's
// value in codes (1..255, as the window is and as the vtk.js peer takes it; default the middle
// of the window). window.runBench(n) draws n frames synchronously, reading a pixel back after
// each so the GPU work is counted, and returns median and p95 ms.
import { openPageDataset } from '../../src/app/datasetLoader.js';
import { benchTransferFunction } from '../../src/shared/transferFunctions.js';
import { datasetSceneMarkup } from '../../src/shared/sceneMarkup.js';
import { parsePreset, tableFromPoints } from '../../src/shared/transferPoints.js';
import { decodeValue } from '../../src/shared/valueEncoding.js';

const query = new URLSearchParams(location.search);
const base = query.get('dataset').replace(/\/?$/, '/');
const width = Number(query.get('w') ?? 800);
const height = Number(query.get('h') ?? 600);
const [low, high] = (query.get('window') ?? '1:255').split(':').map(Number);
const opacity = Number(query.get('opacity') ?? 0.05);
const presetUrl = query.get('preset');
const style = query.get('style') ?? 'opacity';
const isoCode = Number(query.get('iso') ?? (low + high) / 2);
const variable = query.get('variable') ?? 'temperature';

// the one loader of every page (the contract, and a dataset of another site only when trusted or
// confirmed): the automation that opened the page may trust its data server's origin
// (trustDatasetOrigins, tools/support/chromium.js); a link cannot
const banner = document.getElementById('banner');
const { dataset } = await openPageDataset(base, {
  banner,
  trusted: globalThis.canyonTrustedOrigins ?? [],
}).catch((error) => {
  banner.textContent = error.message;
  banner.hidden = false;
  throw error;
});
// ?preset=URL: an 18-point preset over the window, scaled by ?opacity; else the bench function
const preset = presetUrl ? parsePreset(await (await fetch(presetUrl)).json(), presetUrl) : null;
// the scene takes the isosurface in the variable's units: the value the code stands for
const range = dataset.variables[variable]?.range ?? [0, 1];
document.getElementById('view').innerHTML =
  `<x3d id="scene" width="${width}px" height="${height}px" showStat="false" showLog="false" showProgress="false">${datasetSceneMarkup(
    dataset,
    base,
    {
      variable,
      frame: Number(query.get('frame') ?? 0),
      width,
      height,
      buildings: query.get('buildings') !== '0',
      sampleDistance: Number(query.get('sd') ?? 0.5),
      style,
      iso: style === 'iso' ? decodeValue(isoCode, range) : null,
    },
  )}</x3d>`;

// x3dom reads the document at load; if that has passed while the dataset was fetched, rescan
if (document.readyState === 'complete' && globalThis.x3dom.canvases.length === 0)
  globalThis.x3dom.reload();

const ready = () => {
  const style = document.getElementById('style')?._x3domNode;
  const volume = document.getElementById('volume')?._x3domNode;
  if (!style || !volume) return requestAnimationFrame(ready);
  if (preset) {
    style.setTransferFunction(tableFromPoints(preset.points, [low, high]));
    // the viewer's global opacity (Canyon's per-voxel factor; the markup attribute means x3dom's)
    style.setOpacityFactor(opacity);
  } else style.setTransferFunction(benchTransferFunction(low, high, opacity));
  const poll = () =>
    (volume.drawStats?.draws ?? 0) > 1 ? (window.ready = true) : requestAnimationFrame(poll);
  poll();
};
ready();

window.runBench = (count) => {
  const canvas = document.getElementById('scene').runtime.canvas;
  const gl = canvas.gl.ctx3d;
  const pixel = new Uint8Array(4);
  const draw = () => {
    canvas.doc.needRender = true;
    canvas.doc.render(canvas.gl);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  };
  for (let n = 0; n < 3; n++) draw();
  const times = [];
  for (let n = 0; n < count; n++) {
    const started = performance.now();
    draw();
    times.push(performance.now() - started);
  }
  times.sort((a, b) => a - b);
  return {
    median: times[count >> 1],
    p95: times[Math.min(count - 1, Math.floor(count * 0.95))],
    n: count,
  };
};
