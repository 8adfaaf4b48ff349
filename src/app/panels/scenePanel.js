// The 3D view: the dataset's scene as x3dom markup in the view, ready once x3dom has made its
// nodes, and a word in the banner when its buildings cannot be had. Not one of the panels of
// index.js: the viewer opens the scene before they mount, and hands it to them (context.scene).
import { datasetSceneMarkup } from '../../shared/sceneMarkup.js';
import { banner } from './banner.js';

const byId = (id) => document.getElementById(id);

/**
 * Builds the scene of `variable` in #view and resolves with its nodes once x3dom has them: its
 * first view frames the buildings and the air about them (datasetOverview's 'region'), its
 * heights stretched by `exaggerate` (1 when absent).
 * @returns {Promise<{ x3dElement: HTMLElement, style: object, volume: object, width: number, height: number, wind: HTMLElement | null }>}
 */
export async function openScene(
  dataset,
  base,
  { variable, second, style, iso, camera, hidden, exaggerate = 1 },
) {
  if (dataset.buildings) checkBuildings(new URL(dataset.buildings, base));
  const view = byId('view');
  const width = view.clientWidth;
  const height = view.clientHeight;
  const x3dElement = document.createElement('x3d');
  x3dElement.id = 'scene';
  for (const [name, value] of Object.entries({
    width: '100%',
    height: '100%',
    showStat: 'false',
    showLog: 'false',
    showProgress: 'false',
  }))
    x3dElement.setAttribute(name, value);
  x3dElement.innerHTML = datasetSceneMarkup(dataset, base.href, {
    variable,
    second,
    style,
    iso,
    width,
    height,
    background: [0.07, 0.08, 0.09],
    camera,
    framing: 'region',
    exaggerate,
    wind: { render: String(!hidden.includes('wind')) },
  });
  view.appendChild(x3dElement);
  if (document.readyState === 'complete') globalThis.x3dom.reload();
  return { x3dElement, width, height, ...(await whenReady(x3dElement)), wind: byId('wind') };
}

/** Says in the banner when the buildings cannot be had (x3dom's Inline would stay silent). */
async function checkBuildings(url) {
  let problem = null;
  try {
    const response = await fetch(url);
    const type = response.headers.get('content-type') ?? '';
    if (!response.ok) problem = `HTTP ${response.status}`;
    else if (/^text\/html\b/i.test(type)) problem = 'the server answered with a web page';
    else if (!/<X3D\b/i.test((await response.text()).slice(0, 4096))) problem = 'not an X3D file';
  } catch (error) {
    problem = error.message;
  }
  if (problem)
    banner(`Cannot load the buildings ${url} (${problem}); the volume is shown without them.`);
}

/** Resolves once x3dom has made the nodes of the scene and its runtime. */
function whenReady(x3dElement) {
  return new Promise((resolve) => {
    const poll = () => {
      const style = byId('style')?._x3domNode;
      const volume = byId('volume')?._x3domNode;
      const wind = byId('wind');
      if (
        style &&
        volume &&
        (!wind || wind._x3domNode) &&
        (!byId('blend') || (byId('blend')._x3domNode && byId('style-b')._x3domNode)) &&
        x3dElement.runtime?.canvas?.doc?._viewarea
      )
        resolve({ style, volume });
      else requestAnimationFrame(poll);
    };
    poll();
  });
}
