// What every test page (test/browser/pages/*.html) shares; a page keeps only its own scene and
// script. A page is its head with x3dom, its <x3d width height> holding its scene, and one module
// script that imports this before its own lines:
//
//   <head> <meta charset> <title> <script src="/vendor/x3dom.js"></script> </head>
//   <x3d width="64px" height="64px"> <scene> … </scene> </x3d>
//   <script type="module"> import { … } from './scaffold.js'; … </script>
//
// x3dom stays a classic script in the head: it reads the scene at window load, and Canyon must
// have registered on it by then, which a module loading it could not promise. Importing this
// registers Canyon (src/canyon.js; a test that answers that request empty sees x3dom alone),
// gives the page its look (page.css: the scene alone at the page's corner, pixel for pixel), and
// the x3d element the id the tests find it by (#scene), with no statistics, log or progress bar.
// What a page's script sets runs before x3dom reads the scene. The tests wait for
// `window.drawn === true` (drawnWhen), then shoot.
import '../../../src/canyon.js';
import './page.css';

/** The page's address parameters. */
export const query = new URLSearchParams(location.search);

const x3d = document.querySelector('x3d');
x3d.id = 'scene';
for (const name of ['showStat', 'showLog', 'showProgress']) x3d.setAttribute(name, 'false');

/**
 * The analytic view, first in the scene: an orthographic camera at z = 10 looking down -z at the
 * 3 × 3 square about the origin (on 64 pixels a 2 × 2 box spans pixels 11 to 53), on black, with
 * nothing culled.
 */
export function analyticView() {
  document
    .querySelector('scene')
    .insertAdjacentHTML(
      'afterbegin',
      '<environment frustumCulling="false"></environment>' +
        '<background skyColor="0 0 0"></background>' +
        '<orthoviewpoint position="0 0 10" fieldOfView="-1.5 -1.5 1.5 1.5" zNear="1" zFar="20">' +
        '</orthoviewpoint>',
    );
}

/**
 * Puts an opaque box of `size` (x3dom's "x y z"), unlit green, in the transform of this id: what
 * stands in the volume's way in the depth tests.
 */
export function greenBox(id, size) {
  document
    .getElementById(id)
    .insertAdjacentHTML(
      'afterbegin',
      '<shape><appearance><material diffuseColor="0 0 0" emissiveColor="0 1 0"></material>' +
        `</appearance><box size="${size}"></box></shape>`,
    );
}

/** Resolves with the x3dom nodes of the elements of these ids, once x3dom has made them all. */
export function x3domNodes(...ids) {
  return new Promise((resolve) => {
    const look = () => {
      const nodes = ids.map((id) => document.getElementById(id)?._x3domNode);
      if (nodes.every(Boolean)) resolve(nodes);
      else requestAnimationFrame(look);
    };
    look();
  });
}

/** How many times a volume node has drawn (0 before it has, or without a node). */
export const draws = (node) => node?.drawStats?.draws ?? 0;

/**
 * Sets window.drawn, what the tests wait for, once `done()` holds, checked a frame at a time, or
 * once Canyon has refused with a message over the scene (.canyon-errors), which the test reads.
 */
export function drawnWhen(done) {
  const poll = () =>
    done() || document.querySelector('.canyon-errors')
      ? (window.drawn = true)
      : requestAnimationFrame(poll);
  poll();
}
