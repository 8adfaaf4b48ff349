// Pinned probes marked in the 3D view: each a small sphere at its probed point in its plot series'
// colour, a child of the grid-frame transform as the sections are (so in grid metres, turned
// with the grid), and its number as an HTML label over the canvas. The label is placed every
// animation frame where the point projects through x3dom's view and projection matrices (as
// x3dom's runtime.calcCanvasPos does), and hidden while the point is behind the camera or off
// the view: an HTML label stays readable over the volume, where a sphere inside it may not.
const byId = (id) => document.getElementById(id);

/**
 * @param {object} options dataset (its grid sizes the spheres)
 * @returns {{ show(pins: { position: number[], colour: string }[]): void, markers: object[] }}
 *   markers: per pin its number, position (grid metres), colour, sphere radius (m) and the
 *   label's place over the canvas ({ x, y } CSS pixels from the view's corner, or null hidden)
 */
export function pinMarkers({ dataset }) {
  const frame = byId('grid-frame');
  const x3dElement = frame.closest('x3d');
  const view = x3dElement.parentElement;
  const group = document.createElement('transform');
  group.id = 'pin-markers';
  frame.appendChild(group);
  const labels = document.createElement('div');
  labels.className = 'pin-labels';
  view.appendChild(labels);
  const radius = markerRadius(dataset.grid);
  const state = { markers: [] };
  let animation = null;
  const place = () => {
    animation = requestAnimationFrame(place);
    const project = projector(x3dElement, frame, view);
    if (!project) return;
    state.markers.forEach((marker, n) => {
      const at = project(marker.position);
      marker.label = at;
      const label = labels.children[n];
      label.hidden = at === null;
      if (at) label.style.transform = `translate(${at.x}px, ${at.y}px)`;
    });
  };
  state.show = (pins) => {
    state.markers = pins.map(({ position, colour }, n) => ({
      number: n + 1,
      position: [...position],
      colour,
      radius,
      label: null,
    }));
    group.innerHTML = state.markers.map(sphereMarkup).join('');
    labels.replaceChildren(
      ...state.markers.map((marker) => {
        const label = document.createElement('span');
        label.textContent = String(marker.number);
        label.style.borderColor = marker.colour;
        label.hidden = true;
        return label;
      }),
    );
    if (state.markers.length > 0 && animation === null) animation = requestAnimationFrame(place);
    if (state.markers.length === 0 && animation !== null) {
      cancelAnimationFrame(animation);
      animation = null;
    }
  };
  return state;
}

/**
 * A sphere's radius in metres: a hundredth of the grid's diagonal, so that it shows at the
 * overview's distance, and no less than half a cell, so that it stands out of its voxel.
 */
function markerRadius({ dimensions, spacing }) {
  const sides = dimensions.map((n, axis) => n * spacing[axis]);
  return Math.max(0.01 * Math.hypot(...sides), 0.5 * Math.min(spacing[0], spacing[1]));
}

/**
 * A sphere at a point (grid metres), unlit in its colour ('#rrggbb'), not pickable (the probe's
 * pick looks for buildings). x3dom takes colours as linear and writes them gamma-encoded (1/2.2),
 * so the colour goes in decoded, to come out as the plot's.
 */
function sphereMarkup({ position, colour, radius, number }) {
  const rgb = [1, 3, 5].map((at) =>
    ((parseInt(colour.slice(at, at + 2), 16) / 255) ** 2.2).toFixed(4),
  );
  return `<transform class="pin-marker" data-pin="${number}" translation="${position.join(' ')}"><shape isPickable="false"><appearance><material diffuseColor="0 0 0" emissiveColor="${rgb.join(' ')}"></material></appearance><sphere radius="${radius}"></sphere></shape></transform>`;
}

/**
 * The function from a grid point (metres) to its place over the view ({ x, y } CSS pixels from
 * the view's corner), null when it is behind the camera or outside the canvas; null before
 * x3dom has the scene.
 */
function projector(x3dElement, frame, view) {
  const viewarea = x3dElement.runtime?.canvas?.doc?._viewarea;
  const node = frame._x3domNode;
  const canvas = x3dElement.querySelector('canvas');
  if (!viewarea || !node || !canvas) return null;
  const fields = globalThis.x3dom.fields;
  const toWorld = node.getCurrentTransform();
  const toEye = viewarea.getViewMatrix();
  const toClip = viewarea.getWCtoCCMatrix();
  const box = canvas.getBoundingClientRect();
  const corner = view.getBoundingClientRect();
  return ([x, y, z]) => {
    const world = toWorld.multMatrixPnt(new fields.SFVec3f(x, y, z));
    // the camera looks down its -z: a point at z >= 0 in its frame is behind it
    if (toEye.multMatrixPnt(world).z >= 0) return null;
    const clip = toClip.multFullMatrixPnt(world);
    if (Math.abs(clip.x) > 1 || Math.abs(clip.y) > 1) return null;
    return {
      x: box.left - corner.left + ((clip.x + 1) / 2) * box.width,
      y: box.top - corner.top + ((1 - clip.y) / 2) * box.height,
    };
  };
}
