// Figures for papers: "Save image" renders the 3D view at 1, 2 or 4 times the window's pixels and
// saves it as PNG with the title, the time and the colour legend (with its ticks in the
// variable's units) drawn in. The view is rendered again at that size (not scaled up): the
// volume, buildings and lines are as sharp as the GPU draws them. Its fieldset (#figure, made
// here) holds the movie's row too (recordPanel.js).
const byId = (id) => document.getElementById(id);
const BAND = 44;
const MARKUP = `<fieldset id="figure">
  <legend>Figure</legend>
  <div class="row">
    <label>size
      <select id="image-scale">
        <option value="1">1 × the view</option>
        <option value="2" selected>2 × the view</option>
        <option value="4">4 × the view</option>
      </select></label>
    <button id="save-image">Save image</button>
  </div>
</fieldset>`;

export const exportPanel = {
  name: 'export',
  keys: [],
  /** @returns {{ render(scale: number): Promise<HTMLCanvasElement> }} */
  mount({ dataset, variable, entry, second, scene, sidebar, panels }) {
    sidebar.insertAdjacentHTML('beforeend', MARKUP);
    return figures({
      x3dElement: scene.x3dElement,
      volume: scene.volume,
      title: () =>
        `${dataset.name ?? 'Canyon'}: ${variable}${entry.units ? ` (${entry.units})` : ''}${second ? ` with ${second}` : ''}`,
      subtitle: () => byId('time-label').textContent,
      furniture: panels.furniture,
    });
  },
};

/**
 * @param {object} options x3dElement, volume (its node, to know when a frame is drawn), title()
 *   and subtitle() (texts drawn in), legend (the legend's canvas and ticks element), furniture
 *   (the map furniture's handle, furniturePanel.js, drawn over the view; or null)
 * @returns {{ render(scale: number): Promise<HTMLCanvasElement> }}
 */
function figures({ x3dElement, volume, title, subtitle, furniture }) {
  const panel = {
    /** The view at `scale` × its pixels, with its title, time and legend, as a canvas. */
    async render(scale) {
      const view = byId('view');
      const canvas = x3dElement.querySelector('canvas');
      const [width, height] = [view.clientWidth, view.clientHeight];
      const saved = view.style.cssText;
      // the view as large as the figure for a few frames; x3dom follows its element's size
      view.style.cssText += `;width:${width * scale}px;height:${height * scale}px;flex:none`;
      try {
        await framesDrawn(x3dElement, volume, () => canvas.width >= width * scale);
        return compose(canvas, scale, title(), subtitle(), furniture);
      } finally {
        view.style.cssText = saved;
        x3dElement.runtime.canvas.doc.needRender = true;
      }
    },
  };
  byId('save-image').addEventListener('click', async () => {
    const scale = Number(byId('image-scale').value);
    const figure = await panel.render(scale);
    figure.toBlob((blob) => {
      const link = document.createElement('a');
      link.href = URL.createObjectURL(blob);
      link.download = `${title().replace(/[^\w.-]+/g, '_')}.png`;
      link.click();
      setTimeout(() => URL.revokeObjectURL(link.href), 1000);
    }, 'image/png');
  });
  return panel;
}

/** Resolves once `ready()` holds and two more frames of the volume are drawn. */
async function framesDrawn(x3dElement, volume, ready) {
  for (let n = 0; n < 600; n++) {
    x3dElement.runtime.canvas.doc.needRender = true;
    await new Promise((resolve) => requestAnimationFrame(resolve));
    if (!ready()) continue;
    const drawn = volume.drawStats?.draws ?? 0;
    for (let m = 0; m < 300 && (volume.drawStats?.draws ?? 0) < drawn + 2; m++) {
      x3dElement.runtime.canvas.doc.needRender = true;
      await new Promise((resolve) => requestAnimationFrame(resolve));
    }
    return;
  }
  throw new Error('the view did not take the figure size; try a smaller one');
}

/**
 * The figure: the rendered view with its map furniture, a band with the title and time, the
 * legend at the bottom.
 */
function compose(canvas, scale, title, subtitle, furniture) {
  const figure = document.createElement('canvas');
  figure.width = canvas.width;
  figure.height = canvas.height + BAND * scale;
  const context = figure.getContext('2d');
  context.fillStyle = '#121416';
  context.fillRect(0, 0, figure.width, figure.height);
  context.drawImage(canvas, 0, BAND * scale);
  context.save();
  context.translate(0, BAND * scale);
  furniture?.draw(context, canvas.width, canvas.height, scale);
  context.restore();
  context.fillStyle = '#e8e8e8';
  context.font = `${16 * scale}px system-ui, sans-serif`;
  context.fillText(title, 12 * scale, 20 * scale);
  context.font = `${12 * scale}px system-ui, sans-serif`;
  context.fillText(subtitle, 12 * scale, 37 * scale);
  drawLegends(context, scale, figure.height);
  return figure;
}

/** Each shown colour bar with its name (where it has one) and tick labels, bottom left as in the page. */
function drawLegends(context, scale, bottom) {
  const bars = [
    ['legend', 'legend-name'],
    ['legend-b', 'legend-b-name'],
    ['section-legend', 'section-legend-name'],
    ['wind-legend', 'wind-legend-name'],
  ]
    .map(([id, name]) => [byId(id), byId(`${id}-ticks`), name ? byId(name) : null])
    .filter(([bar]) => bar && !bar.closest('[hidden], .layer-off'));
  let y = bottom - 12 * scale;
  for (const [bar, ticks, name] of bars.reverse()) {
    const [w, h] = [bar.width * scale, bar.height * scale];
    const label = name && !name.hidden ? name.textContent : '';
    const above = label ? 14 * scale : 0;
    y -= h + 16 * scale + above;
    context.fillStyle = 'rgba(18, 20, 22, 0.75)';
    context.fillRect(8 * scale, y - 4 * scale - above, w + 16 * scale, h + 22 * scale + above);
    context.drawImage(bar, 16 * scale, y, w, h);
    context.fillStyle = '#e8e8e8';
    context.font = `${11 * scale}px system-ui, sans-serif`;
    if (label) context.fillText(label, 16 * scale, y - 4 * scale);
    for (const tick of ticks.children) {
      // ticks are placed by their left offset in percent of the bar
      const at = parseFloat(tick.style.left) / 100;
      if (!Number.isFinite(at)) continue;
      const text = tick.textContent;
      const x = 16 * scale + at * w - context.measureText(text).width / 2;
      context.fillText(text, x, y + h + 13 * scale);
    }
  }
}
