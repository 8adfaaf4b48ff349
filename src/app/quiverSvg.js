// The quiver's arrows as SVG (windQuiver.js computes them): each a shaft centred on its cell
// with a two-barbed head, in the map's metres (an SVG whose viewBox is the section's extent,
// north up), its stroke the same width however the map is scaled; and the reference arrow beside
// the map, in pixels, at the same scale.
const SVG = 'http://www.w3.org/2000/svg';

/**
 * SVG path data of an arrow centred on (x, y) with components (dx, dy) (the path's units, y
 * down): the shaft and a head of barbs a third of its length (at most `head`) at ±25°.
 */
export function arrowPath(x, y, dx, dy, head = Infinity) {
  const length = Math.hypot(dx, dy);
  if (!(length > 0)) return '';
  const [x0, y0, x1, y1] = [x - dx / 2, y - dy / 2, x + dx / 2, y + dy / 2];
  const barb = Math.min(head, length / 3);
  const angle = Math.atan2(dy, dx);
  const barbs = [angle + Math.PI - 0.44, angle + Math.PI + 0.44].map(
    (a) =>
      `M${fixed(x1)},${fixed(y1)}L${fixed(x1 + barb * Math.cos(a))},${fixed(y1 + barb * Math.sin(a))}`,
  );
  return `M${fixed(x0)},${fixed(y0)}L${fixed(x1)},${fixed(y1)}${barbs.join('')}`;
}

const fixed = (value) => Number(value.toFixed(3));

/**
 * Draws the quiver's arrows (class wind-arrow, with data-u and data-v in m/s) into `svg` over a
 * section spanning `extent` ([[x0, x1], [y0, y1]], metres).
 */
export function drawQuiver(svg, { arrows, metresPerSpeed, stride }, extent, spacing) {
  const [[x0, x1], [y0, y1]] = extent;
  svg.setAttribute('viewBox', `${x0} 0 ${x1 - x0} ${y1 - y0}`);
  svg.setAttribute('preserveAspectRatio', 'none');
  const head = 0.4 * stride * Math.min(...spacing);
  svg.replaceChildren(
    ...arrows.map(({ x, y, u, v }) => {
      const arrow = document.createElementNS(SVG, 'path');
      // y down in the SVG: north is up
      arrow.setAttribute(
        'd',
        arrowPath(x, y1 - (y - y0), u * metresPerSpeed, -v * metresPerSpeed, head),
      );
      arrow.setAttribute('class', 'wind-arrow');
      arrow.dataset.u = String(u);
      arrow.dataset.v = String(v);
      return arrow;
    }),
  );
}

/** The reference arrow of `pixels` length (pointing east) in an SVG beside the map. */
export function drawQuiverKey(svg, pixels) {
  const width = Math.ceil(pixels) + 4;
  svg.setAttribute('width', String(width));
  svg.setAttribute('height', '12');
  svg.setAttribute('viewBox', `0 0 ${width} 12`);
  const arrow = document.createElementNS(SVG, 'path');
  arrow.setAttribute('d', arrowPath(width / 2, 6, pixels, 0, 6));
  arrow.setAttribute('class', 'wind-arrow');
  svg.replaceChildren(arrow);
}
