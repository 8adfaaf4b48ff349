// The viewer's panels, listed once, in the order they mount (and their fieldsets stand in the
// side panel). The viewer (viewer.js) opens the dataset and its scene, then mounts each panel on
// one context; the address (urlState.js) is every panel's keys put together. A panel module
// exports one object:
//   name            the panel's name: its handle is context.panels[name] to the panels after it
//   keys            its address keys (urlState.js reads and writes them all), each
//                     { name, defaults, parse(query, state, problems), format(state) }:
//                     name      the query parameter ('t')
//                     defaults  the state's fields it reads into, at their values when absent
//                               ({ time: 0 })
//                     parse     reads the URLSearchParams `query` into `state`; a value it cannot
//                               use leaves the default and says why in a line of `problems`
//                     format    the query entries of `state` ([['t', '3.5']]; [] at the default)
//   mount(context)  builds the panel and returns (or resolves with) its handle, or null
// The context (viewer.js makes it):
//   dataset, base       the dataset (dataset.json, validated) and its folder's URL
//   scalars             the names of its scalar variables
//   variable, entry     the variable drawn: its name, its description (dataset.variables[name])
//   second              the second variable drawn over it, or null
//   frameUrls           the variable's frames (absolute URLs)
//   scene               the 3D view, opened: { x3dElement, width, height (of the view), style
//                       (the first variable's OpacityMapVolumeStyle node), volume (its
//                       VolumeData node), wind (the wind's VolumeData element, or null) }
//   sidebar             the side panel (#panel): a panel appends its fieldset here
//   state               the state the address opened with (every panel's keys)
//   current             the state the address keeps: a panel sets its keys' fields here, then
//   share()             writes the address (soon: once for several changes)
//   reopen(changes)     opens the viewer again, at current's address with `changes`
//   panels              the handles of the panels mounted so far, by name: a panel reaches
//                       those before it here (the probe: panels.time, panels.transfer), and
//                       hears any other, before or after it, by its events (the section map
//                       hears the sections')
//   on(event, listener), emit(event, payload)
//                       the panels' events; emit calls the listeners in the order they came and
//                       resolves once every promise they return has:
//     'frame'           { position, playing }: the time moved (timePanel; position a frame,
//                       fractional when blended, playing while playback runs)
//     'probe'           a probe's result, or null (probePanel; it waits for the listeners)
//     'sections'        { frame, horizontal, vertical }: the sections drawn (sectionPanel)
// The markup a panel does not make (index.html's header, the layers' fieldset its controls
// share, the legends over the view, the footer) is named at the top of its module; its own CSS
// is beside it (NAME.css). A panel module is read in Node too (urlState.js, and its tests): its
// top imports nothing that needs a page (no CSS, jQuery UI or uPlot); mount imports those
// (`await import('./NAME.css')`).
// window.canyonViewer, the tests' handle, is made of the panels' handles in one place
// (viewerHandle in viewer.js). Adding a panel is a module and a line below (a test may add its
// own at runtime, as PANELS is the list the viewer and the address read). banner.js and
// scenePanel.js are the page's, not panels: main opens the scene before any panel mounts.
import { variablePanel } from './variablePanel.js';
import { stylePanel } from './stylePanel.js';
import { layersPanel } from './layersPanel.js';
import { timePanel } from './timePanel.js';
import { framesPanel } from './framesPanel.js';
import { sectionMapPanel } from './sectionMapPanel.js';
import { transferPanel } from './transferPanel.js';
import { secondPanel } from './secondPanel.js';
import { windPanel } from './windPanel.js';
import { cameraPanel } from './cameraPanel.js';
import { furniturePanel } from './furniturePanel.js';
import { probePanel } from './probePanel.js';
import { plotsPanel } from './plotsPanel.js';
import { sectionPanel } from './sectionPanel.js';
import { exportPanel } from './exportPanel.js';
import { recordPanel } from './recordPanel.js';
import { appearancePanel } from './appearancePanel.js';
import { detailPanel } from './detailPanel.js';

export const PANELS = [
  variablePanel,
  stylePanel,
  layersPanel,
  timePanel,
  framesPanel,
  sectionMapPanel,
  transferPanel,
  secondPanel,
  windPanel,
  cameraPanel,
  furniturePanel,
  probePanel,
  plotsPanel,
  sectionPanel,
  exportPanel,
  recordPanel,
  appearancePanel,
  detailPanel,
];
